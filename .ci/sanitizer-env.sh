# The sanitizer job's run-time options (sourced by .ci/test-all.sh; source it before running
# ctest in a -DPOLYSMOOTH_SANITIZE=ON build by hand). Any sanitizer report ends the process with
# exit code 86, which no test and no command accepts (the polysmooth command exits 0, 1, 2 or 3;
# a test skip is 77): an abort cannot pass as a refusal. No suppressions: VTK 9.2's one report
# (vtkSmoothPolyDataFilter's new[]/delete mismatch) cannot be suppressed by name with GCC 12's
# ASan, so that check is off in the two test processes that run it (Filters/Testing/Cxx and
# Benchmarks CMakeLists.txt); LeakSanitizer is off in the tests' Python (cmake/sanitizer/python3.in).
# allocator_may_return_null=1: a malloc too large fails as it does without ASan (VTK reports it,
# the command refuses the file: TestHostileInput's huge declared sizes) instead of aborting.
export ASAN_OPTIONS="exitcode=86:detect_leaks=1:allocator_may_return_null=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="exitcode=86:halt_on_error=1:print_stacktrace=1"
# LP_NUM_THREADS=0: Mesa's software renderer (llvmpipe) draws on the calling thread. Otherwise its
# rasterizer threads are still alive when LeakSanitizer checks at exit, and its tracer, which
# suspends every thread, now and then crashes on them (CI: "Tracer caught signal 11", twice in a
# row on the report's command). The images are the same.
export LP_NUM_THREADS=0
