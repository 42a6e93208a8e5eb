//! Prints the counts of every plan the chips' firmware times
//! ([`xcheck_cost::chip_plans`]): a `# <walk>` line per walk (the golden
//! scenarios, then each random stream), then one line per plan of it,
//! `<products> <table reads> <sine/cosine pairs>`. `cargo xcheck report
//! --targets` reads it to turn the chips' cycles per plan into a bound
//! ([`xcheck::ci::bound`]).

fn main() {
    use std::fmt::Write as _;
    let mut out = String::new();
    for (walk, plans) in xcheck_cost::chip_plans() {
        let _ = writeln!(out, "# {walk}");
        for c in plans {
            let _ = writeln!(out, "{} {} {}", c.products, c.table_reads, c.sin_cos);
        }
    }
    print!("{out}");
}
