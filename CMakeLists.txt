cmake_minimum_required(VERSION 3.20)
project(aniso VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ANISO_WERROR "Treat warnings as errors" ON)
option(ANISO_TESTS "Build the tests" ON)
option(ANISO_INDEX64 "64-bit vertex and cell indices (meshes over 2^31 - 1 entities; more memory)" OFF)
option(ANISO_BENCH "Build the Google Benchmark kernels" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer for the whole build (`make sanitize`, run by CI):
# any UB report aborts the test that hit it rather than scrolling past in its output.
option(ANISO_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer harnesses (tests/fuzz, `make fuzz`): clang, every target instrumented for coverage
# and with ASan + UBSan, the harnesses linking libFuzzer's main.
# The Python module (python/: pybind11, numpy); its static libraries then need position-independent
# code. Off in the sanitizer and fuzz builds: an instrumented extension needs its runtime preloaded
# into the interpreter.
option(ANISO_PYTHON "Build the Python module (pybind11)" ON)
option(ANISO_FUZZ "Build the libFuzzer harnesses of the readers (clang)" OFF)
if(ANISO_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ANISO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(ANISO_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  # PIC alone would let every exported function be interposed at load time, which stops GCC from
  # inlining them inside their own library; nothing here is interposed
  add_compile_options(-fno-semantic-interposition)
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(ANISO_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)  # PNG pictures (src/io/png.cpp)

# One static library per layer; a layer links only the layers below it
# (core <- expr, mesh <- metric <- io, model <- adapt <- fem <- pipeline <- apps).
function(aniso_layer name)
  cmake_parse_arguments(L "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  if(srcs)
    add_library(aniso_${name} STATIC ${srcs})
    target_include_directories(aniso_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(aniso_${name} PUBLIC ${L_DEPS})
  else()  # a layer with headers only (so far)
    add_library(aniso_${name} INTERFACE)
    target_include_directories(aniso_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(aniso_${name} INTERFACE ${L_DEPS})
  endif()
endfunction()

aniso_layer(core)
if(ANISO_INDEX64)
  target_compile_definitions(aniso_core PUBLIC ANISO_INDEX64)
  # GCC 12 at -O3 infers sizes above PTRDIFF_MAX for vectors sized by a 64-bit Index (a known
  # false positive of its value ranges: the sizes come from vector::size())
  target_compile_options(aniso_core PUBLIC -Wno-alloc-size-larger-than)
endif()
aniso_layer(expr DEPS aniso_core)
aniso_layer(mesh DEPS aniso_core)
aniso_layer(metric DEPS aniso_mesh aniso_expr)
aniso_layer(io DEPS aniso_mesh aniso_metric ZLIB::ZLIB)
aniso_layer(model DEPS aniso_metric aniso_mesh)
aniso_layer(adapt DEPS aniso_model)
aniso_layer(fem DEPS aniso_mesh aniso_expr Eigen3::Eigen)
aniso_layer(pipeline DEPS aniso_adapt aniso_fem aniso_io aniso_metric aniso_expr)
# Distributed adaptation by parts (METIS: Debian's libmetis-dev, which ships no CMake config)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
find_package(Threads REQUIRED)  # --threads: parts adapted on threads (src/parallel/distributed.cpp)
aniso_layer(parallel DEPS aniso_adapt ${METIS_LIBRARY} Threads::Threads)
target_include_directories(aniso_parallel PRIVATE ${METIS_INCLUDE_DIR})

# What the command line and the Python module share: the reports (text and JSON), reading
# inputs, planar meshes written in 3D, the Hessian metric's options (apps/aniso/report.cpp,
# common.cpp, metric_options.cpp)
add_library(aniso_frontend STATIC apps/aniso/report.cpp apps/aniso/common.cpp apps/aniso/metric_options.cpp)
target_link_libraries(aniso_frontend PUBLIC aniso_pipeline CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(aniso_frontend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/apps)
file(GLOB app_srcs CONFIGURE_DEPENDS apps/aniso/*.cpp)
list(REMOVE_ITEM app_srcs ${CMAKE_CURRENT_SOURCE_DIR}/apps/aniso/report.cpp ${CMAKE_CURRENT_SOURCE_DIR}/apps/aniso/common.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/apps/aniso/metric_options.cpp)
add_executable(aniso ${app_srcs})
target_link_libraries(aniso PRIVATE aniso_frontend aniso_parallel aniso_pipeline aniso_adapt aniso_io CLI11::CLI11 nlohmann_json::nlohmann_json)
# `mpirun -np K aniso adapt` (apps/aniso/mpi.cpp) with Debian's OpenMPI when it is there
# (off in the sanitizer build: OpenMPI's runtime leaks by design, which LeakSanitizer reports)
option(ANISO_MPI "Build `aniso` with MPI (distributed adaptation under mpirun)" ON)
if(ANISO_MPI AND NOT ANISO_FUZZ)
  find_package(MPI COMPONENTS CXX REQUIRED)
  target_compile_definitions(aniso PRIVATE ANISO_MPI)
  target_link_libraries(aniso PRIVATE MPI::MPI_CXX)
endif()
if(ANISO_PYTHON)
  add_subdirectory(python)
endif()

if(ANISO_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ANISO_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(ANISO_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
