# Core unit tests (no framework, no LAMMPS): one program per core module, each run by ctest.
# Every test carries the label `core`; with VF_SANITIZE also `sanitize`.
set(VF_CORE_TESTS test_beadrod test_fluid_drag test_registries test_impact test_stability
  test_field_dispersion test_trimesh test_orientation test_wall_motion test_rest_state
  test_bead_fluid test_wall_sweep test_rest_exchange test_wall_contact test_fiber_topology
  test_beadrod_book test_wall_pass test_trajectory_text)
foreach(t ${VF_CORE_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE vortexfiber_core)
  target_compile_options(${t} PRIVATE -Wall -Wextra)
  add_test(NAME core.${t} COMMAND ${t})
  if(VF_SANITIZE)
    set_tests_properties(core.${t} PROPERTIES LABELS "core;sanitize"
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0;UBSAN_OPTIONS=print_stacktrace=1")
  else()
    set_tests_properties(core.${t} PROPERTIES LABELS core)
  endif()
endforeach()
