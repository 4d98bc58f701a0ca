# libFuzzer targets (clang only), under ASan and UBSan. Built by the `fuzz` preset; run by
# scripts/fuzz for a bounded time. Each links only the library it drives.
function(radbake_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  radbake_warnings(fuzz_${name})
endfunction()

# The firmware's frame decoder and session state machine.
radbake_fuzzer(frames radbake_session)
radbake_fuzzer(session radbake_session)

# The host's side: what a board, a scene file or a UF2 file hands it.
if(TARGET radbake_target)
  radbake_fuzzer(link radbake_target)  # TargetLink, RemoteScene
  radbake_fuzzer(obj radbake_scene)
  radbake_fuzzer(gltf radbake_scene)
  radbake_fuzzer(mesher radbake_scene)
endif()
# The UF2 checker is Python: an embedded interpreter runs it (libpython3-dev).
find_package(Python3 REQUIRED COMPONENTS Development.Embed)
radbake_fuzzer(uf2 Python3::Python)
target_compile_definitions(fuzz_uf2 PRIVATE RADBAKE_UF2_SCRIPTS="${PROJECT_SOURCE_DIR}/cmake")
