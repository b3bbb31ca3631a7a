#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang-14, ASan + UBSan, asserts on) and runs each
# for a bounded time from its seed corpus:
#   bash scripts/fuzz.sh [SECONDS] [BUILD_DIR] [TARGET…]
# SECONDS defaults to 60 a target, BUILD_DIR to build-fuzz under the repository root, the targets
# to all of them (model_json target_file urdf cli_parsers trajectory_csv). New inputs go to BUILD_DIR/corpus/,
# never into the repository; a finding (crash, leak, UB, uncaught exception, timeout) leaves its
# input in BUILD_DIR/findings/ and makes this script fail. The file readers' inputs go up to 1 MiB
# (-max_len). Extra libFuzzer flags, which come after it: FUZZ_FLAGS="-max_len=8192".
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-60}
build=${2:-$root/build-fuzz}
shift $(($# < 2 ? $# : 2))
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then
  targets=(model_json target_file urdf cli_parsers trajectory_csv)
fi

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# Reports with file and line (llvm-14's symbolizer is not on PATH under that name).
if [[ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]]; then
  export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
fi
# Everything is instrumented for coverage (fuzzer-no-link); the fuzz targets link libFuzzer.
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
flags+=" -fno-omit-frame-pointer"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++-14 "-DCMAKE_CXX_FLAGS=$flags" \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -UNDEBUG" "${launcher[@]}" \
  -DSCREWIK_BUILD_FUZZERS=ON -DSCREWIK_BUILD_TESTS=OFF -DSCREWIK_BUILD_APPS=OFF \
  -DSCREWIK_BUILD_BENCHMARKS=OFF -DSCREWIK_WITH_CERES=OFF -DSCREWIK_WITH_NLOPT=OFF \
  -DSCREWIK_WITH_KDL=OFF
cmake --build "$build" -j "${SCREWIK_JOBS:-$(nproc)}" --target "${targets[@]/#/fuzz_}"

export LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
mkdir -p "$build/findings"
for target in "${targets[@]}"; do
  mkdir -p "$build/corpus/$target"
  echo "fuzz_$target: ${seconds} s"
  # The file readers get inputs up to 1 MiB (without -max_len, libFuzzer stays near its 4096-byte
  # default): deep nesting and long texts are what large files bring. Command-line values stay
  # short.
  max_len=-max_len=1048576
  if [[ $target == cli_parsers ]]; then max_len=; fi
  # shellcheck disable=SC2086  # FUZZ_FLAGS is a list of flags; an empty max_len is none
  "$build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/findings/$target-" $max_len ${FUZZ_FLAGS:-} \
    "$build/corpus/$target" "$root/tests/fuzz/corpus/$target"
done
