# libFuzzer target over Decoder::decode (FULLBACK_FUZZ=ON with clang; see scripts/fuzz.sh).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "FULLBACK_FUZZ needs clang (libFuzzer); protocol fuzzer not built")
  return()
endif()
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# Instrument the libraries themselves (the decoder and the parameter tables it applies) for
# coverage and ASan/UBSan, not just the harness.
foreach(lib fullback_protocol fullback_param_wire)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
endforeach()
add_executable(protocol_decode_fuzzer decode_fuzzer.cpp)
target_compile_options(protocol_decode_fuzzer PRIVATE ${fuzz_flags})
target_link_options(protocol_decode_fuzzer PRIVATE ${fuzz_flags})
target_link_libraries(protocol_decode_fuzzer PRIVATE fullback_protocol fullback_warnings)
