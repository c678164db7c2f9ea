# The Python module: aniso._aniso (pybind11) and the package around it, laid out in
# ${CMAKE_BINARY_DIR}/python/aniso so that PYTHONPATH=build/python imports it from the build.
# Debian's interpreter, where python3-numpy, -pytest and -meshio are (a pyenv or conda python
# earlier on the PATH has none of them); -DPython3_EXECUTABLE=... builds for another one
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(WARNING "pybind11 or Python 3 development files not found: the Python module is not built (make deps installs them)")
  return()
endif()

set(ANISO_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/aniso)
file(GLOB py_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_aniso ${py_srcs})
target_link_libraries(_aniso PRIVATE aniso_frontend aniso_pipeline aniso_adapt aniso_io nlohmann_json::nlohmann_json)
# pybind11 hides the module's symbols; its own casts trip -Wshadow in a few headers
target_compile_options(_aniso PRIVATE -Wno-shadow)
set_target_properties(_aniso PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ANISO_PYTHON_DIR})

# The pure-Python part of the package, copied beside the extension at every build
file(GLOB py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/aniso/*.py)
set(py_copies)
foreach(f ${py_files})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${ANISO_PYTHON_DIR}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${ANISO_PYTHON_DIR}/${name}
                     DEPENDS ${f} VERBATIM)
  list(APPEND py_copies ${ANISO_PYTHON_DIR}/${name})
endforeach()
add_custom_target(aniso_python ALL DEPENDS _aniso ${py_copies})
set(ANISO_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "the interpreter the module is built for")
