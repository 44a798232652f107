# OPENSIM_FUZZ=ON: every library is built with coverage for libFuzzer and with ASan/UBSan
# (UB aborts), so the fuzz targets in fuzz/ find bugs in the project's code, not only theirs.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "OPENSIM_FUZZ needs clang (libFuzzer): use the fuzz preset, CC=clang CXX=clang++")
endif()
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)
