# libFuzzer targets of the file readers (docs/hardening.md). Built by the `fuzz` preset (clang,
# -fsanitize=fuzzer,address,undefined) with only the libraries the readers need.
foreach(reader mission scenario octree run_folder)
  add_executable(fuzz_${reader} ${reader}_fuzz.cpp)
  target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  marsupial_warnings(fuzz_${reader})
endforeach()
target_link_libraries(fuzz_mission PRIVATE marsupial::mission)
target_link_libraries(fuzz_scenario PRIVATE marsupial::mission)
target_link_libraries(fuzz_octree PRIVATE marsupial::maps)
target_link_libraries(fuzz_run_folder PRIVATE marsupial::eval_files)
