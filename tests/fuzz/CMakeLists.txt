# libFuzzer targets, built only with -DMANIFOLD_FUZZ=ON and clang (see scripts/fuzz.sh, which
# also passes -DMANIFOLD_SANITIZE=address,undefined so every library runs under ASan/UBSan).
if(MANIFOLD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MANIFOLD_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  # Coverage instrumentation for the code under test; the fuzzer runtime links into the target.
  target_compile_options(manifold_usarsim PRIVATE -fsanitize=fuzzer-no-link)
  add_executable(usarsim_fuzz usarsim_fuzz.cpp)
  target_link_libraries(usarsim_fuzz PRIVATE manifold::usarsim)
  target_compile_options(usarsim_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(usarsim_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(usarsim_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endif()
