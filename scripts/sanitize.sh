#!/usr/bin/env bash
# The sanitizer check. Builds cdsp with clang, AddressSanitizer (leaks
# included) and UndefinedBehaviorSanitizer into build-sanitize/ and runs the
# whole test suite there; then builds the libFuzzer targets the same way,
# with coverage instrumentation, into build-fuzz/ and runs each for a
# bounded time. Any test failure, sanitizer report, crash or hang ends the
# script with a non-zero status.
#
#   scripts/sanitize.sh            install, build, test, fuzz
#   scripts/sanitize.sh --tests    install, build, test
#   scripts/sanitize.sh --fuzz     install, build, fuzz
#
# CDSP_FUZZ_SECONDS (default 60) bounds each fuzzer's run; the readers of
# the four formats share one budget of that length.
set -euo pipefail

root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
fuzz_seconds=${CDSP_FUZZ_SECONDS:-60}
what=${1:-all}

"$root_dir/scripts/setup.sh" --deps clang libclang-rt-14-dev chromium chromium-driver \
  python3-selenium

# Eigen turns to its own aligned allocator under AddressSanitizer, which
# cannot free matrices Ceres (built without it) allocated; glibc's malloc is
# 16-byte aligned either way, so Eigen's usual allocator is kept.
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
flags+=" -fno-omit-frame-pointer -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
# Line tables are all a sanitizer's stack trace needs, and build much faster
# than full debug information.
optimize=("-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG"
          "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG")
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS="suppressions=$root_dir/tests/lsan_suppressions.txt:print_suppressions=0"

if [[ "$what" == all || "$what" == --tests ]]; then
  CC=clang CXX=clang++ cmake -S "$root_dir" -B "$root_dir/build-sanitize" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "${optimize[@]}" "-DCMAKE_CXX_FLAGS=$flags" -DCDSP_BUILD_BENCHMARKS=OFF \
    -DCDSP_BUILD_PYTHON=OFF
  cmake --build "$root_dir/build-sanitize" -j "$(nproc)"
  ctest --test-dir "$root_dir/build-sanitize" --output-on-failure -j "$(nproc)"
fi

if [[ "$what" == all || "$what" == --fuzz ]]; then
  # Coverage for the whole library, so that its code guides the fuzzers.
  CC=clang CXX=clang++ cmake -S "$root_dir" -B "$root_dir/build-fuzz" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "${optimize[@]}" "-DCMAKE_CXX_FLAGS=$flags -fsanitize=fuzzer-no-link" \
    -DCDSP_BUILD_TESTS=OFF -DCDSP_BUILD_EXAMPLES=OFF -DCDSP_BUILD_BENCHMARKS=OFF -DCDSP_BUILD_FUZZERS=ON \
    -DCDSP_BUILD_PYTHON=OFF
  cmake --build "$root_dir/build-fuzz" -j "$(nproc)"
  "$root_dir/build-fuzz/fuzz/run_fuzzers.sh" "$fuzz_seconds"
fi
