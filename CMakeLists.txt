cmake_minimum_required(VERSION 3.25)
project(voxlab VERSION 0.1.0 LANGUAGES CXX)

# Release by default: users regenerate timing tables with this build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(VOXLAB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VOXLAB_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(VOXLAB_WITH_VTK "Build side-by-side benchmarks against VTK (needs libvtk9-dev)" OFF)
set(VOXLAB_EXCLUDE_SOURCES "" CACHE STRING "Regex of engine/test sources to leave out (work in progress in a shared tree)")
set(VOXLAB_SANITIZE "" CACHE STRING "Sanitizers for a checking build: address;undefined or thread")
option(VOXLAB_BUILD_FUZZERS "Build the libFuzzer targets (tests/fuzz; needs clang)" OFF)

if(VOXLAB_SANITIZE)
  string(REPLACE ";" "," _san "${VOXLAB_SANITIZE}")
  add_compile_options(-fsanitize=${_san} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${_san})
  # Undefined behaviour stops the program: a finding must fail its test, not scroll past.
  if("undefined" IN_LIST VOXLAB_SANITIZE)
    add_compile_options(-fno-sanitize-recover=undefined)
    add_link_options(-fno-sanitize-recover=undefined)
  endif()
endif()
if(VOXLAB_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VOXLAB_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++-14; the fuzz preset sets it)")
  endif()
  # Coverage instrumentation everywhere; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# --- dependencies (Debian 12 packages, installed by scripts/install-deps.sh) -----------------
find_package(TBB CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
# OIIO 2.4's exported target lists /usr/include/opencv4, which Debian does not ship without
# libopencv-core-dev: drop it so consumers configure.
foreach(_prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(_dirs OpenImageIO::OpenImageIO ${_prop})
  if(_dirs)
    list(FILTER _dirs EXCLUDE REGEX "opencv4")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${_prop} "${_dirs}")
  endif()
endforeach()
# OpenVDB ships only a Find module on Debian; append so its FindTBB does not shadow TBB's config.
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)

# DCMTK (libdcmtk-dev) for DICOM RT Structure Sets (engine/contour/rtstruct.cpp only). Debian's
# DCMTKConfig.cmake works on Debian 12; fall back to find_path/find_library if it is missing or
# does not define the imported target.
find_package(DCMTK CONFIG QUIET)
if(TARGET DCMTK::dcmdata)
  set(VOXLAB_DCMTK_LIBS DCMTK::dcmdata DCMTK::oflog DCMTK::ofstd)
else()
  find_path(DCMTK_DCMDATA_INCLUDE dcmtk/dcmdata/dctk.h)
  find_library(DCMTK_DCMDATA_LIB dcmdata)
  find_library(DCMTK_OFLOG_LIB oflog)
  find_library(DCMTK_OFSTD_LIB ofstd)
  if(NOT DCMTK_DCMDATA_INCLUDE OR NOT DCMTK_DCMDATA_LIB OR NOT DCMTK_OFLOG_LIB OR NOT DCMTK_OFSTD_LIB)
    message(FATAL_ERROR "DCMTK not found: install libdcmtk-dev (scripts/install-deps.sh)")
  endif()
  add_library(voxlab_dcmtk INTERFACE)
  target_include_directories(voxlab_dcmtk INTERFACE ${DCMTK_DCMDATA_INCLUDE})
  target_link_libraries(voxlab_dcmtk INTERFACE ${DCMTK_DCMDATA_LIB} ${DCMTK_OFLOG_LIB} ${DCMTK_OFSTD_LIB})
  set(VOXLAB_DCMTK_LIBS voxlab_dcmtk)
endif()

# niftilib (libnifti2-dev) validates NIfTI-1/-2 headers and computes their sform/qform
# (engine/io/nifti_reader.cpp only). Its Debian CMake config is broken: find the files directly.
find_path(NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti)
find_path(ZNZ_INCLUDE_DIR znzlib.h PATH_SUFFIXES nifti)
find_library(NIFTI2_LIB nifti2)
find_library(ZNZ_LIB znz)
if(NOT NIFTI_INCLUDE_DIR OR NOT ZNZ_INCLUDE_DIR OR NOT NIFTI2_LIB OR NOT ZNZ_LIB)
  message(FATAL_ERROR "niftilib not found: install libnifti2-dev (scripts/install-deps.sh)")
endif()
add_library(voxlab_nifti INTERFACE)
target_include_directories(voxlab_nifti SYSTEM INTERFACE ${NIFTI_INCLUDE_DIR} ${ZNZ_INCLUDE_DIR})
target_link_libraries(voxlab_nifti INTERFACE ${NIFTI2_LIB} ${ZNZ_LIB} ZLIB::ZLIB m)

find_program(GIT_EXECUTABLE git)

set(VOXLAB_WARNINGS -Wall -Wextra -Wno-unused-parameter)

# --- engine: the algorithm library ----------------------------------------------------------
file(GLOB_RECURSE VOXLAB_ENGINE_SOURCES CONFIGURE_DEPENDS engine/*.cpp)
list(FILTER VOXLAB_ENGINE_SOURCES EXCLUDE REGEX "engine/stages/")
if(VOXLAB_EXCLUDE_SOURCES)
  list(FILTER VOXLAB_ENGINE_SOURCES EXCLUDE REGEX "${VOXLAB_EXCLUDE_SOURCES}")
endif()
add_library(voxlab_engine STATIC ${VOXLAB_ENGINE_SOURCES})
target_include_directories(voxlab_engine PUBLIC ${CMAKE_SOURCE_DIR}/engine)
target_compile_options(voxlab_engine PRIVATE ${VOXLAB_WARNINGS})
# The packet closest-distance kernel: no floating-point contraction, so that its generic and AVX2
# builds (and every SIMD lane) compute bit-identical point–triangle distances.
set_source_files_properties(engine/voxelise/closest_packet.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi")
# renderFast's packet path likewise (fast_packet_avx2.cpp: lanes bit-identical to single rays), and
# iso.fast's vertex lanes (fast_vertices_avx2.cpp: bit-identical to EdgeSampler::point()).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set_source_files_properties(engine/voxelise/closest_packet_avx2.cpp engine/volren/fast_packet_avx2.cpp
                              engine/isosurface/fast_vertices_avx2.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-mavx2")
  set_source_files_properties(engine/volren/fast_packet_avx512.cpp PROPERTIES COMPILE_OPTIONS
                              "-ffp-contract=off;-mavx512f;-mavx512bw;-mavx512dq;-mavx512vl;-Wno-uninitialized;-Wno-maybe-uninitialized")
  # iso.fast's cell passes (fast_cells_avx512.cpp): integer code, byte permutes and bit transposes.
  set_source_files_properties(engine/isosurface/fast_cells_avx512.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx512f;-mavx512bw;-mavx512dq;-mavx512vl;-mavx512vbmi;-mgfni;-Wno-uninitialized;-Wno-maybe-uninitialized")
else()
  set_source_files_properties(engine/voxelise/closest_packet_avx2.cpp engine/volren/fast_packet_avx2.cpp
                              engine/volren/fast_packet_avx512.cpp engine/isosurface/fast_vertices_avx2.cpp
                              PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()
target_link_libraries(voxlab_engine PUBLIC
  TBB::tbb yaml-cpp OpenMeshCore OpenMeshTools embree fmt::fmt ZLIB::ZLIB
  OpenImageIO::OpenImageIO OpenVDB::openvdb)
# PRIVATE: only rtstruct.cpp includes DCMTK headers; the libraries still link into every binary.
target_link_libraries(voxlab_engine PRIVATE ${VOXLAB_DCMTK_LIBS} voxlab_nifti)

# --- stages: thin adapters registered statically; an OBJECT library so the linker keeps them --
file(GLOB VOXLAB_STAGE_SOURCES CONFIGURE_DEPENDS engine/stages/*.cpp)
add_library(voxlab_stages OBJECT ${VOXLAB_STAGE_SOURCES})
target_compile_options(voxlab_stages PRIVATE ${VOXLAB_WARNINGS})
target_link_libraries(voxlab_stages PUBLIC voxlab_engine)

# --- driver ---------------------------------------------------------------------------------
file(GLOB VOXLAB_DRIVER_SOURCES CONFIGURE_DEPENDS experiments/driver/*.cpp)
list(FILTER VOXLAB_DRIVER_SOURCES EXCLUDE REGEX "experiments/driver/main.cpp")
# MPI (OpenMPI from Debian: libopenmpi-dev, openmpi-bin) spreads one sweep over the ranks of an
# mpirun job; without it every run is a single process (experiments/driver/mpi/mpi_none.cpp).
# AUTO (the default) follows what is installed at each configure, so installing MPI later and
# re-running cmake turns it on.
set(VOXLAB_WITH_MPI AUTO CACHE STRING "Run sweeps over MPI ranks (mpirun -n N voxlab run ...): AUTO, ON or OFF")
find_package(MPI COMPONENTS CXX QUIET)
if(VOXLAB_WITH_MPI STREQUAL "AUTO")
  set(_voxlab_mpi ${MPI_CXX_FOUND})
elseif(VOXLAB_WITH_MPI)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "VOXLAB_WITH_MPI=ON but MPI was not found: install libopenmpi-dev (scripts/install-deps.sh)")
  endif()
  set(_voxlab_mpi ON)
else()
  set(_voxlab_mpi OFF)
endif()
if(_voxlab_mpi)
  list(APPEND VOXLAB_DRIVER_SOURCES experiments/driver/mpi/mpi_run.cpp)
else()
  list(APPEND VOXLAB_DRIVER_SOURCES experiments/driver/mpi/mpi_none.cpp)
endif()
add_library(voxlab_driver STATIC ${VOXLAB_DRIVER_SOURCES})
target_include_directories(voxlab_driver PUBLIC ${CMAKE_SOURCE_DIR}/experiments/driver)
target_compile_options(voxlab_driver PRIVATE ${VOXLAB_WARNINGS})
target_link_libraries(voxlab_driver PUBLIC voxlab_engine)
if(_voxlab_mpi)
  # Only mpi_run.cpp includes mpi.h; its C API is all it uses (no deprecated C++ bindings).
  target_link_libraries(voxlab_driver PRIVATE MPI::MPI_CXX)
  target_compile_definitions(voxlab_driver PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  message(STATUS "voxlab: MPI ${MPI_CXX_VERSION} (mpirun -n N voxlab run ...)")
endif()
# Only the driver and tests know the source path (engine objects stay path-independent).
target_compile_definitions(voxlab_driver PRIVATE VOXLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The revision `voxlab --version` prints, stamped on every build (rewritten only when it changes).
set(VOXLAB_REVISION_HEADER ${CMAKE_BINARY_DIR}/generated/voxlab_revision.h)
add_custom_target(voxlab_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${VOXLAB_REVISION_HEADER} -P ${CMAKE_SOURCE_DIR}/cmake/stamp_revision.cmake
  BYPRODUCTS ${VOXLAB_REVISION_HEADER} COMMENT "voxlab: stamping the git revision")
add_dependencies(voxlab_driver voxlab_revision)
target_include_directories(voxlab_driver PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(voxlab_driver PRIVATE VOXLAB_VERSION="${PROJECT_VERSION}" VOXLAB_YAML_CPP_VERSION="${yaml-cpp_VERSION}")

add_executable(voxlab experiments/driver/main.cpp $<TARGET_OBJECTS:voxlab_stages>)
target_compile_options(voxlab PRIVATE ${VOXLAB_WARNINGS})
target_link_libraries(voxlab PRIVATE voxlab_driver voxlab_engine)

# --- tests ----------------------------------------------------------------------------------
if(VOXLAB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE VOXLAB_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  list(FILTER VOXLAB_TEST_SOURCES EXCLUDE REGEX "tests/fuzz/")
  if(VOXLAB_EXCLUDE_SOURCES)
    list(FILTER VOXLAB_TEST_SOURCES EXCLUDE REGEX "${VOXLAB_EXCLUDE_SOURCES}")
  endif()
  add_executable(voxlab_tests ${VOXLAB_TEST_SOURCES} $<TARGET_OBJECTS:voxlab_stages>)
  # tests/ for the shared test helpers; experiments/ for the benchmarks' generators (bench/*.h) that
  # tests reuse.
  target_include_directories(voxlab_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/experiments)
  target_link_libraries(voxlab_tests PRIVATE voxlab_driver voxlab_engine GTest::gtest_main)
  target_compile_definitions(voxlab_tests PRIVATE
    VOXLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    VOXLAB_TEST_DIR="${CMAKE_SOURCE_DIR}/tests"
    VOXLAB_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
    VOXLAB_BIN="$<TARGET_FILE:voxlab>")
  add_dependencies(voxlab_tests voxlab)
  # teem (libteem-dev), the reference NRRD reader of tests/io/test_nrrd_teem.cpp; optional: the
  # test skips without it. Its CMake config is broken on Debian, so find the files directly.
  find_path(TEEM_INCLUDE_DIR teem/nrrd.h)
  find_library(TEEM_LIB teem)
  if(TEEM_INCLUDE_DIR AND TEEM_LIB)
    target_include_directories(voxlab_tests SYSTEM PRIVATE ${TEEM_INCLUDE_DIR})
    target_link_libraries(voxlab_tests PRIVATE ${TEEM_LIB})
    target_compile_definitions(voxlab_tests PRIVATE VOXLAB_HAVE_TEEM)
  endif()
  gtest_discover_tests(voxlab_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  # A real single-node Slurm started by the script runs a sweep as a job array and merges it
  # (skipped when slurm-wlm or munge is not installed).
  add_test(NAME slurm.ArraySweepMergesToTheSingleRun
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/slurm/array_sweep.sh $<TARGET_FILE:voxlab>
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(slurm.ArraySweepMergesToTheSingleRun PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL ON)
endif()

# --- fuzz targets (libFuzzer): one per reader, run by scripts/fuzz.sh -------------------------
# The reader targets link only the readers (a dozen files, quick to build); fuzz_config needs the
# whole stage registry.
if(VOXLAB_BUILD_FUZZERS)
  set(VOXLAB_FUZZ_READER_SOURCES
    engine/io/nrrd_reader.cpp engine/io/nifti_reader.cpp engine/io/orientation.cpp engine/io/raw_reader.cpp engine/io/vdb_io.cpp
    engine/core/volume.cpp engine/core/sparse_volume.cpp engine/core/mesh.cpp engine/core/mesh_file.cpp
    engine/core/mesh_import.cpp engine/core/mesh_ply.cpp engine/core/mesh_obj.cpp
    engine/core/contours.cpp engine/contour/contour_io.cpp engine/contour/rtstruct.cpp)
  add_library(voxlab_fuzz_readers STATIC ${VOXLAB_FUZZ_READER_SOURCES})
  target_include_directories(voxlab_fuzz_readers PUBLIC ${CMAKE_SOURCE_DIR}/engine ${CMAKE_SOURCE_DIR}/tests/fuzz)
  target_link_libraries(voxlab_fuzz_readers PUBLIC TBB::tbb OpenMeshCore OpenMeshTools fmt::fmt ZLIB::ZLIB
                        OpenVDB::openvdb ${VOXLAB_DCMTK_LIBS} voxlab_nifti)
  file(GLOB VOXLAB_FUZZ_SOURCES CONFIGURE_DEPENDS tests/fuzz/fuzz_*.cpp)
  foreach(_src ${VOXLAB_FUZZ_SOURCES})
    get_filename_component(_name ${_src} NAME_WE)
    if(_name STREQUAL "fuzz_config")
      add_executable(${_name} ${_src} $<TARGET_OBJECTS:voxlab_stages>)
      target_include_directories(${_name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/fuzz)
      target_link_libraries(${_name} PRIVATE voxlab_driver voxlab_engine)
    else()
      add_executable(${_name} ${_src})
      target_link_libraries(${_name} PRIVATE voxlab_fuzz_readers)
    endif()
    target_link_options(${_name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# --- benchmarks -----------------------------------------------------------------------------
if(VOXLAB_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
  file(GLOB VOXLAB_BENCH_SOURCES CONFIGURE_DEPENDS experiments/bench/*.cpp)
  foreach(_src ${VOXLAB_BENCH_SOURCES})
    get_filename_component(_name ${_src} NAME_WE)
    add_executable(${_name} ${_src} $<TARGET_OBJECTS:voxlab_stages>)
    target_link_libraries(${_name} PRIVATE voxlab_driver voxlab_engine benchmark::benchmark)
  endforeach()
endif()

# --- VTK side-by-side benchmarks (opt-in: -DVOXLAB_WITH_VTK=ON, needs libvtk9-dev) -----------
# Only bench_isosurface links VTK (vtkMarchingCubes and vtkFlyingEdges3D live in FiltersCore;
# vtkImageData in CommonDataModel, vtkSMPTools in CommonCore, the pipeline in
# CommonExecutionModel); it sees VOXLAB_HAVE_VTK. Nothing else changes with the option.
if(VOXLAB_WITH_VTK)
  if(NOT VOXLAB_BUILD_BENCH)
    message(WARNING "VOXLAB_WITH_VTK=ON has no effect without VOXLAB_BUILD_BENCH=ON")
  else()
    find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel FiltersCore)
    message(STATUS "voxlab: VTK ${VTK_VERSION} for bench_isosurface")
    if(TARGET bench_isosurface)
      target_link_libraries(bench_isosurface PRIVATE ${VTK_LIBRARIES})
      target_compile_definitions(bench_isosurface PRIVATE VOXLAB_HAVE_VTK)
      vtk_module_autoinit(TARGETS bench_isosurface MODULES ${VTK_LIBRARIES})
    endif()
  endif()
endif()
