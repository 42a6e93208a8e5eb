# ClusterFuzzLite batch fuzzing: every target of fuzz/, in parallel, for
# an hour every six hours, keeping its corpus between runs (as workflow
# artifacts; set storage-repo to keep it in a git repository instead).
# A crash is reported as a failed run with the input attached; README.md
# ("Fuzzing at scale") says how it becomes a regression test.
name: ClusterFuzzLite batch fuzzing
on:
  schedule:
    - cron: '0 */6 * * *'
  workflow_dispatch:
permissions: read-all
jobs:
  batch:
    runs-on: ubuntu-latest
    concurrency:
      group: ${{ github.workflow }}-${{ github.ref }}
      cancel-in-progress: true
    steps:
      - name: Build the fuzz targets
        id: build
        uses: google/clusterfuzzlite/actions/build_fuzzers@v1
        with:
          language: rust
          sanitizer: address
      - name: Run the fuzz targets
        id: run
        uses: google/clusterfuzzlite/actions/run_fuzzers@v1
        with:
          github-token: ${{ secrets.GITHUB_TOKEN }}
          fuzz-seconds: 3600
          mode: batch
          sanitizer: address
          parallel-fuzzing: true
