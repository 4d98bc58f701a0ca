find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(radbake main.cpp demo_command.cpp devices_command.cpp scene_command.cpp formfactors_command.cpp bake_command.cpp
  bench_command.cpp flash_command.cpp)
target_link_libraries(radbake PRIVATE radbake_flash radbake_benchsweep radbake_bake radbake_analytic radbake_reference radbake_formfactor radbake_scene CLI11::CLI11 nlohmann_json::nlohmann_json)
radbake_warnings(radbake)
# `radbake flash` with no IMAGE: the Pico image of the boards' cross build (host/target's images folder).
target_compile_definitions(radbake PRIVATE
  RADBAKE_DEFAULT_PICO_UF2="${RADBAKE_QEMU_IMAGES_DIR}/rp2040-pico/boards/rp2040-pico/radbake-rp2040-pico.uf2")
# One translation unit: CLI11 2.1 (Debian's) defines its validators as namespace-scope objects in
# the header, so every file including it compiled ~1 MB of the same code (8 s each in release,
# 25 s under the sanitizers); joined, the command files pay for it once.
set_target_properties(radbake PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
