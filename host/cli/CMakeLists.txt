find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(radbake main.cpp demo_command.cpp devices_command.cpp scene_command.cpp formfactors_command.cpp bake_command.cpp
  bench_command.cpp)
target_link_libraries(radbake PRIVATE radbake_benchsweep radbake_bake radbake_host radbake_formfactor radbake_scene CLI11::CLI11 nlohmann_json::nlohmann_json)
radbake_warnings(radbake)
