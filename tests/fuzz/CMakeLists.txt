# libFuzzer targets (clang): configure with -DSPLINEPACE_FUZZ=ON and CXX=clang++; scripts/fuzz
# does it. The whole build carries -fsanitize=fuzzer-no-link,address,undefined.
foreach(target readers expressions fit_place)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE splinepace splinepace_job splinepace_io splinepace_expr)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
