# libFuzzer harnesses of every reader (`make fuzz`; clang only). The whole build is instrumented
# (ANISO_FUZZ in the top CMakeLists.txt); each harness links libFuzzer's main.
function(aniso_fuzzer name source ext)
  add_executable(${name} ${source})
  target_compile_definitions(${name} PRIVATE ANISO_FUZZ_EXT="${ext}")
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

aniso_fuzzer(fuzz_medit_ascii fuzz_mesh.cpp ".mesh" aniso_io)
aniso_fuzzer(fuzz_medit_binary fuzz_mesh.cpp ".meshb" aniso_io)
aniso_fuzzer(fuzz_gmsh fuzz_mesh.cpp ".msh" aniso_io)
aniso_fuzzer(fuzz_stl fuzz_mesh.cpp ".stl" aniso_io)
aniso_fuzzer(fuzz_sol fuzz_sol.cpp ".sol" aniso_io)
aniso_fuzzer(fuzz_solb fuzz_sol.cpp ".solb" aniso_io)
aniso_fuzzer(fuzz_expression fuzz_expression.cpp "" aniso_expr)
aniso_fuzzer(fuzz_problem fuzz_problem.cpp ".json" aniso_pipeline nlohmann_json::nlohmann_json)
