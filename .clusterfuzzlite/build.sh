#!/bin/bash -eu
# Builds every cargo-fuzz target of fuzz/ (one per file in
# fuzz/fuzz_targets/, the same that `cargo xcheck fuzz` runs) into $OUT,
# each with its seed corpus (written by fuzz/src/seeds.rs: the golden
# scenarios and the example scenario files).
cd "$SRC/gait/fuzz"
cargo run --release --bin seeds
cargo fuzz build -O
for source in fuzz_targets/*.rs; do
  target=$(basename "$source" .rs)
  cp "target/x86_64-unknown-linux-gnu/release/$target" "$OUT/"
  if [ -d "corpus/$target" ] && [ -n "$(ls -A "corpus/$target")" ]; then
    (cd "corpus/$target" && zip -q -r "$OUT/${target}_seed_corpus.zip" .)
  fi
done
