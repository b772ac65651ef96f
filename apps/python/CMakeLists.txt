# The `sdafarm` Python package: _sdafarm (pybind11, over the same libraries as `sda`) and its
# pure-Python half, laid out in the build tree as build/python/sdafarm (docs/python.md).
# Debian's interpreter, whose python3-pytest the tests run under, before any other on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)
pybind11_add_module(_sdafarm bindings.cc)
target_link_libraries(_sdafarm PRIVATE sda::cli sda::cli_service sda::coordinator_policy sda::worker_generator sda::options)
# GCC 12 sees "potential null dereferences" inside libstdc++ as pybind11 instantiates it.
# (On the source, so that it comes after sda::options' -Wnull-dereference.)
set_source_files_properties(bindings.cc PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
set(package_dir ${CMAKE_BINARY_DIR}/python/sdafarm)
set_target_properties(_sdafarm PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
foreach(file __init__.py __init__.pyi py.typed)
  configure_file(sdafarm/${file} ${package_dir}/${file} COPYONLY)
endforeach()
