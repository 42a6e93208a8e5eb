# ClusterFuzzLite's build image for Rust: nightly, cargo-fuzz, libFuzzer.
FROM gcr.io/oss-fuzz-base/base-builder-rust:v1
COPY . $SRC/gait
WORKDIR $SRC/gait
COPY .clusterfuzzlite/build.sh $SRC/
