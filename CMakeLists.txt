cmake_minimum_required(VERSION 3.20)
project(vortexfiber LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# VF_CORE_ONLY: build the engine-neutral core alone (no LAMMPS, no Python needed);
# VF_BUILD_TESTS: its unit tests in tests/core, run by ctest; VF_SANITIZE: core and tests with
# -fsanitize=address,undefined (Debug unless a build type is given). All OFF by default:
# `pip install .` builds the plug-in only. docs/validation.md, "Core unit tests".
option(VF_CORE_ONLY "build only the engine-neutral core (no LAMMPS plug-in)" OFF)
option(VF_BUILD_TESTS "build the core unit tests (ctest)" OFF)
option(VF_SANITIZE "build the core and its tests with -fsanitize=address,undefined" OFF)
# VF_DEBIAN_LAMMPS: the launcher vortexfiber-lmp against Debian's liblammps-dev (20220106), built
# when that package (and libfmt-dev) is found; never in `pip install .` (docs/engines.md)
option(VF_DEBIAN_LAMMPS "build vortexfiber-lmp where Debian's liblammps-dev is found" ON)
# VF_LIGGGHTS: the launcher vortexfiber-liggghts against Debian's libliggghts-dev (3.8.0), built
# when that package is found; never in `pip install .` (docs/engines.md)
option(VF_LIGGGHTS "build vortexfiber-liggghts where Debian's libliggghts-dev is found" ON)
if(NOT CMAKE_BUILD_TYPE)
  if(VF_SANITIZE)
    set(CMAKE_BUILD_TYPE Debug)
  else()
    set(CMAKE_BUILD_TYPE Release)
  endif()
endif()
if(VF_SANITIZE AND NOT VF_CORE_ONLY)
  message(FATAL_ERROR "vortexfiber: VF_SANITIZE needs VF_CORE_ONLY=ON (a sanitized core cannot be "
    "loaded into lmp as a plug-in)")
endif()
if(VF_SANITIZE)
  set(VF_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
endif()

# engine-neutral physics (no LAMMPS header)
file(GLOB VF_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src_fix/core/*.cpp)
add_library(vortexfiber_core STATIC ${VF_CORE_SOURCES})
target_include_directories(vortexfiber_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src_fix/core)
if(VF_SANITIZE)
  target_compile_options(vortexfiber_core PUBLIC ${VF_SANITIZE_FLAGS})
  target_link_options(vortexfiber_core PUBLIC ${VF_SANITIZE_FLAGS})
endif()

# the registries of drag laws, torque laws and wall models as a library without LAMMPS symbols,
# read by vortexfiber.styles() with ctypes (the plug-in itself cannot be opened outside LAMMPS);
# not named *plugin.so, so LAMMPS does not try to load it
add_library(vortexfiber_styles MODULE ${CMAKE_CURRENT_SOURCE_DIR}/src_fix/core/styles.cpp)
target_link_libraries(vortexfiber_styles PRIVATE vortexfiber_core)
set_target_properties(vortexfiber_styles PROPERTIES PREFIX "" SUFFIX ".so")

if(VF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/core)
endif()

if(VF_CORE_ONLY)
  return()
endif()

# The LAMMPS to build against is the one the Python interpreter has (PyPI wheel `lammps`).
# Its bundled CMake config points to a wrong prefix, so headers are located from the package.
find_package(Python REQUIRED COMPONENTS Interpreter)
execute_process(
  COMMAND "${Python_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/find_lammps.py"
  OUTPUT_VARIABLE _vf_paths OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _vf_rc)
if(NOT _vf_rc EQUAL 0)
  message(FATAL_ERROR "vortexfiber: cannot locate the LAMMPS Python package: ${_vf_paths}")
endif()
list(GET _vf_paths 0 LAMMPS_INCLUDE_DIR)
list(GET _vf_paths 1 MPI_INCLUDE_DIR)
list(GET _vf_paths 2 LAMMPS_VERSION_STRING)
list(GET _vf_paths 3 LAMMPS_VERSION_NUMBER)
message(STATUS "vortexfiber: LAMMPS headers ${LAMMPS_INCLUDE_DIR}, MPI headers ${MPI_INCLUDE_DIR}, version ${LAMMPS_VERSION_STRING}")

# the plain-MPI collectives that the fix adapters of both engines share (header only)
set(VF_MPI_GLUE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src_fix/mpi)

# the LAMMPS plug-in: a MODULE whose LAMMPS and MPI symbols resolve from the host process
file(GLOB VF_LAMMPS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src_fix/lammps/*.cpp)
add_library(vortexfiberplugin MODULE ${VF_LAMMPS_SOURCES})
target_include_directories(vortexfiberplugin PRIVATE ${LAMMPS_INCLUDE_DIR} ${MPI_INCLUDE_DIR}
  ${VF_MPI_GLUE_DIR})
target_compile_definitions(vortexfiberplugin PRIVATE LAMMPS_SMALLBIG
  VF_LAMMPS_VERSION="${LAMMPS_VERSION_STRING}" VF_LAMMPS_VERSION_NUMBER=${LAMMPS_VERSION_NUMBER})
target_link_libraries(vortexfiberplugin PRIVATE vortexfiber_core)
set_target_properties(vortexfiberplugin PROPERTIES PREFIX "" SUFFIX ".so")

# vortexfiber-lmp: an executable linking Debian's liblammps (no PLUGIN package there), the
# same fixes compiled against its headers (LAMMPS 29 Sep 2021), Debian's OpenMPI and fmt
if(VF_DEBIAN_LAMMPS AND NOT DEFINED SKBUILD_PROJECT_NAME)
  # Debian's liblammps is built with Debian's OpenMPI: use its compiler wrappers, not an MPI that
  # comes first on PATH (the MPICH of a Python environment has another MPI_Comm type)
  foreach(_w c cxx)
    string(TOUPPER ${_w} _lang)
    if(NOT DEFINED MPI_${_lang}_COMPILER AND EXISTS /usr/bin/mpi${_w}.openmpi)
      set(MPI_${_lang}_COMPILER /usr/bin/mpi${_w}.openmpi CACHE FILEPATH "Debian's OpenMPI wrapper")
    endif()
  endforeach()
  find_package(LAMMPS CONFIG QUIET PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/LAMMPS
    NO_DEFAULT_PATH)
  find_package(fmt CONFIG QUIET)
  if(LAMMPS_FOUND AND fmt_FOUND)
    message(STATUS "vortexfiber: Debian LAMMPS ${LAMMPS_VERSION} found: building vortexfiber-lmp")
    set(_vf_glue ${VF_LAMMPS_SOURCES})    # the fixes, without the plug-in entry point
    list(REMOVE_ITEM _vf_glue ${CMAKE_CURRENT_SOURCE_DIR}/src_fix/lammps/plugin.cpp)
    add_executable(vortexfiber-lmp ${CMAKE_CURRENT_SOURCE_DIR}/src_launcher/main.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/src_launcher/fmt_bridge.cpp ${_vf_glue})
    target_include_directories(vortexfiber-lmp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src_fix/lammps
      ${VF_MPI_GLUE_DIR})
    target_compile_options(vortexfiber-lmp PRIVATE
      -include ${CMAKE_CURRENT_SOURCE_DIR}/src_launcher/fmt_bridge.h)
    target_compile_definitions(vortexfiber-lmp PRIVATE VF_LAMMPS_VERSION_NUMBER=${LAMMPS_VERSION})
    target_link_libraries(vortexfiber-lmp PRIVATE vortexfiber_core LAMMPS::lammps fmt::fmt)
    install(TARGETS vortexfiber-lmp RUNTIME DESTINATION bin)
  else()
    message(STATUS "vortexfiber: Debian's liblammps-dev and libfmt-dev not both found: no "
      "vortexfiber-lmp (apt-get install liblammps-dev libfmt-dev)")
  endif()
endif()

# vortexfiber-liggghts: an executable linking Debian's libliggghts (LIGGGHTS-PUBLIC 3.8.0, the
# LAMMPS API of 2013) with the adapters of src_fix/liggghts, built with Debian's OpenMPI
if(VF_LIGGGHTS AND NOT DEFINED SKBUILD_PROJECT_NAME)
  find_path(LIGGGHTS_INCLUDE_DIR lammps.h PATHS /usr/include/liggghts NO_DEFAULT_PATH)
  find_library(LIGGGHTS_LIBRARY liggghts)
  find_program(VF_OPENMPI_CXX mpicxx.openmpi)
  if(LIGGGHTS_INCLUDE_DIR AND LIGGGHTS_LIBRARY AND VF_OPENMPI_CXX)
    message(STATUS "vortexfiber: Debian LIGGGHTS found (${LIGGGHTS_LIBRARY}): building "
      "vortexfiber-liggghts")
    execute_process(COMMAND ${VF_OPENMPI_CXX} --showme:incdirs OUTPUT_VARIABLE _vf_ompi_inc
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${VF_OPENMPI_CXX} --showme:libdirs OUTPUT_VARIABLE _vf_ompi_libdir
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    separate_arguments(_vf_ompi_inc)
    find_library(VF_OPENMPI_LIBRARY mpi PATHS ${_vf_ompi_libdir} NO_DEFAULT_PATH)
    file(GLOB VF_LIGGGHTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src_fix/liggghts/*.cpp)
    add_executable(vortexfiber-liggghts ${CMAKE_CURRENT_SOURCE_DIR}/src_launcher/main_liggghts.cpp
      ${VF_LIGGGHTS_SOURCES})
    # Debian's OpenMPI headers before any other MPI (the mpi.h of a Python environment)
    target_include_directories(vortexfiber-liggghts BEFORE PRIVATE ${_vf_ompi_inc})
    target_include_directories(vortexfiber-liggghts PRIVATE
      ${CMAKE_CURRENT_SOURCE_DIR}/src_fix/liggghts ${VF_MPI_GLUE_DIR} ${LIGGGHTS_INCLUDE_DIR})
    target_compile_definitions(vortexfiber-liggghts PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
    target_link_libraries(vortexfiber-liggghts PRIVATE vortexfiber_core ${LIGGGHTS_LIBRARY}
      ${VF_OPENMPI_LIBRARY})
    install(TARGETS vortexfiber-liggghts RUNTIME DESTINATION bin)
  else()
    message(STATUS "vortexfiber: Debian's libliggghts-dev (and OpenMPI) not found: no "
      "vortexfiber-liggghts (apt-get install liggghts libliggghts-dev)")
  endif()
endif()

if(DEFINED SKBUILD_PROJECT_NAME)
  install(TARGETS vortexfiberplugin vortexfiber_styles LIBRARY DESTINATION vortexfiber/lib)
else()
  install(TARGETS vortexfiberplugin vortexfiber_styles LIBRARY DESTINATION lib)
endif()
