#!/usr/bin/env bash
# The sanitizer configuration of CI, to run by hand as well:
#   bash scripts/sanitizer-build.sh asan [BUILD_DIR]   whole project and suite, clang-14 -O1,
#                                                      asserts on, ASan + UBSan; every ctest test
#   bash scripts/sanitizer-build.sh tsan [BUILD_DIR]   core + native solvers with TSan; the
#                                                      threads and workspace pool tests
# BUILD_DIR defaults to build-asan / build-tsan under the repository root. Needs the packages of
# `bash scripts/setup.sh --print-packages sanitizers`. Uses ccache when it is installed.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:?usage: sanitizer-build.sh asan|tsan [BUILD_DIR]}
build=${2:-$root/build-$mode}
jobs=${SCREWIK_JOBS:-$(nproc)}

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # With debug info ccache hashes the build directory too; without it, the package tests' nested
  # builds (tests/package) reuse this build's objects.
  export CCACHE_NOHASHDIR=1
fi
# Reports with file and line (llvm-14's symbolizer is not on PATH under that name).
if [[ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]]; then
  export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
fi
# -UNDEBUG after CMake's own flags: assertions (Eigen's and ours) are on. -O1 keeps it quick
# enough; line tables give symbolised reports.
common=(-G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -UNDEBUG" "${launcher[@]}")

case "$mode" in
  asan)
    flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
    # The benchmarks are not a test: they are built and run in Release builds only.
    cmake -S "$root" -B "$build" "${common[@]}" "-DCMAKE_CXX_FLAGS=$flags" \
      -DSCREWIK_BUILD_BENCHMARKS=OFF
    cmake --build "$build" -j "$jobs"
    # Leaks inside urdfdom (third-party) only; none in screwik (tests/sanitizers/lsan.supp).
    export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1
    export LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0
    export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
    ctest --test-dir "$build" -j "$jobs" --output-on-failure -LE python
    # Python tests load an ASan-built module into /usr/bin/python3, which is not instrumented:
    # the ASan runtime is preloaded, and leak detection is off because CPython frees its own
    # objects lazily at exit (every run would report them).
    LD_PRELOAD=$(clang++-14 -print-file-name=libclang_rt.asan-x86_64.so) \
      ASAN_OPTIONS=detect_leaks=0 ctest --test-dir "$build" -j "$jobs" --output-on-failure -L python
    ;;
  tsan)
    cmake -S "$root" -B "$build" "${common[@]}" "-DCMAKE_CXX_FLAGS=-fsanitize=thread" \
      -DSCREWIK_WITH_CERES=OFF -DSCREWIK_WITH_NLOPT=OFF -DSCREWIK_WITH_KDL=OFF \
      -DSCREWIK_WITH_URDF=OFF -DSCREWIK_BUILD_APPS=OFF -DSCREWIK_BUILD_BENCHMARKS=OFF
    # The threads test (robots shared by threads, BatchSolver's pool with its progress and stop)
    # and the workspace pool of the Python Solver.
    cmake --build "$build" -j "$jobs" --target native_threads_test core_workspace_pool_test
    export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
    ctest --test-dir "$build" -j "$jobs" --output-on-failure -R '^(NativeThreads|WorkspacePool)'
    ;;
  *)
    echo "sanitizer-build.sh: unknown mode '$mode' (asan or tsan)" >&2
    exit 2
    ;;
esac
