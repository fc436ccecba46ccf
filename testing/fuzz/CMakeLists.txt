# libFuzzer target; needs clang (configure with CMAKE_CXX_COMPILER=clang++ and
# ISOTET_FUZZ=ON, see README "Fuzzing"). The core is instrumented too.
add_executable(fuzz_surface fuzz_surface.cpp)
target_link_libraries(fuzz_surface PRIVATE IsoTet::Core)
target_compile_options(fuzz_surface PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_surface PRIVATE -fsanitize=fuzzer,address,undefined)
