//! Counts of the engine's costly operations, for the cost property test
//! (`xcheck/cost`): exact 32x32->64 products ([`crate::mac::mac`], which
//! every product goes through), reads of the per-tick tables, and
//! sine/cosine pairs. With the feature `count` (host only: it needs
//! atomics) each is a relaxed atomic increment; without it every call is
//! empty and the engine is what it was.
//!
//! The engine has no loop whose length depends on the input at run time
//! (the tables are filled by `validate`, at compile time on a chip): the
//! count of a plan or a tick is fixed by the branches it takes.

/// What one plan or tick cost.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    /// Exact 32x32->64 products.
    pub products: u32,
    /// Reads of the per-tick tables.
    pub table_reads: u32,
    /// Sine/cosine pairs.
    pub sin_cos: u32,
}

#[cfg(feature = "count")]
mod imp {
    use super::Counts;
    use core::sync::atomic::{AtomicU32, Ordering::Relaxed};

    static PRODUCTS: AtomicU32 = AtomicU32::new(0);
    static TABLE_READS: AtomicU32 = AtomicU32::new(0);
    static SIN_COS: AtomicU32 = AtomicU32::new(0);

    #[inline(always)]
    pub fn product() {
        PRODUCTS.fetch_add(1, Relaxed);
    }
    #[inline(always)]
    pub fn table_reads(n: u32) {
        TABLE_READS.fetch_add(n, Relaxed);
    }
    #[inline(always)]
    pub fn sin_cos() {
        SIN_COS.fetch_add(1, Relaxed);
    }
    pub fn take() -> Counts {
        Counts {
            products: PRODUCTS.swap(0, Relaxed),
            table_reads: TABLE_READS.swap(0, Relaxed),
            sin_cos: SIN_COS.swap(0, Relaxed),
        }
    }
}

#[cfg(not(feature = "count"))]
mod imp {
    use super::Counts;

    #[inline(always)]
    pub fn product() {}
    #[inline(always)]
    pub fn table_reads(_: u32) {}
    #[inline(always)]
    pub fn sin_cos() {}
    pub fn take() -> Counts {
        Counts::default()
    }
}

pub(crate) use imp::{product, sin_cos};

/// `table[k]`, counted as one table read: every run-time read of the
/// per-tick tables goes through here, so the count cannot drift from the
/// code.
#[inline(always)]
pub(crate) fn read(table: &[fixed::types::I16F16], k: usize) -> fixed::types::I16F16 {
    imp::table_reads(1);
    table[k]
}

/// The counts since the last call, and zero them. All zero without the
/// feature `count`. The counters are global: one thread at a time.
pub fn take() -> Counts {
    imp::take()
}
