# Finds LCM 1.3 as Debian packages it (liblcm-dev, liblcm-bin), which ship no CMake config.
# Defines the imported target LCM::lcm, LCM_GEN_EXECUTABLE, and sda_add_lcmtypes().
find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp)
find_library(LCM_LIBRARY lcm)
find_program(LCM_GEN_EXECUTABLE lcm-gen)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LCM REQUIRED_VARS LCM_LIBRARY LCM_INCLUDE_DIR LCM_GEN_EXECUTABLE)

if(LCM_FOUND AND NOT TARGET LCM::lcm)
  add_library(LCM::lcm UNKNOWN IMPORTED)
  set_target_properties(LCM::lcm PROPERTIES
    IMPORTED_LOCATION "${LCM_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LCM_INCLUDE_DIR}")
endif()

# sda_add_lcmtypes(TARGET PACKAGE pkg TYPES name...)
# Generates C++ for each <name>.lcm of the current folder into the build tree and makes TARGET an
# interface library that carries the include path. Types are listed explicitly: no globbing.
function(sda_add_lcmtypes target)
  cmake_parse_arguments(ARG "" "PACKAGE" "TYPES" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/include)
  set(headers)
  foreach(type IN LISTS ARG_TYPES)
    set(src ${CMAKE_CURRENT_SOURCE_DIR}/${type}.lcm)
    set(hdr ${out_dir}/${ARG_PACKAGE}/${type}.hpp)
    add_custom_command(
      OUTPUT ${hdr}
      COMMAND ${LCM_GEN_EXECUTABLE} --cpp --cpp-std c++11 --cpp-hpath ${out_dir} ${src}
      DEPENDS ${src}
      COMMENT "lcm-gen ${type}.lcm"
      VERBATIM)
    list(APPEND headers ${hdr})
  endforeach()
  add_custom_target(${target}_generate DEPENDS ${headers})
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_generate)
  target_include_directories(${target} SYSTEM INTERFACE ${out_dir})
  target_link_libraries(${target} INTERFACE LCM::lcm)
endfunction()
