# PrismShaders.cmake — compile shaders with Prism as part of a CMake build (CMake >= 3.20).
#
#   list(APPEND CMAKE_MODULE_PATH /path/to/prism/cmake)
#   include(PrismShaders)
#   prism_add_shaders(TARGET game_shaders
#                     SOURCES shaders/cube.glsl shaders/sky.glsl
#                     [TARGETS spirv wgsl]             # default: Prism's default targets
#                     [OUTPUT_DIR ${CMAKE_BINARY_DIR}/shaders]   # default: ${CMAKE_CURRENT_BINARY_DIR}/shaders
#                     [DEFINES QUALITY=2 ...] [INCLUDE_DIRS dir ...]
#                     [CODEGEN python c] [OPTIMIZE O|Os|O0] [ALL])
#
# Each source SRC becomes OUTPUT_DIR/<stem>/ (stage files with one stem, e.g. lit.vert + lit.frag, are one
# source compiled by one command) (manifest.json, reflection.json, PROGRAM.STAGE[.TARGET].EXT,
# descriptors, <module>_uniforms.*) through one add_custom_command whose DEPFILE (written by
# `prism compile --depfile`) lists the source and every @include'd file, so editing an include rebuilds
# exactly its dependents. TARGET is a custom target depending on all of them (built by default with ALL);
# add_dependencies(your_exe TARGET) orders it before your code. The variable <TARGET>_OUTPUTS lists the
# manifest.json files, <TARGET>_OUTPUT_DIR the output directory.
#
# The prism command: PRISM_COMMAND (a list, e.g. "python3;-m;toolchain.cli"), else the `prism` program
# found on PATH (PRISM_EXECUTABLE).
cmake_minimum_required(VERSION 3.20)

if(NOT PRISM_COMMAND)
  find_program(PRISM_EXECUTABLE prism)
  if(PRISM_EXECUTABLE)
    set(PRISM_COMMAND "${PRISM_EXECUTABLE}")
  endif()
endif()

function(prism_add_shaders)
  cmake_parse_arguments(PARSE_ARGV 0 arg "ALL" "TARGET;OUTPUT_DIR;OPTIMIZE"
                        "SOURCES;TARGETS;DEFINES;INCLUDE_DIRS;CODEGEN")
  if(NOT arg_TARGET)
    message(FATAL_ERROR "prism_add_shaders: TARGET is required")
  endif()
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "prism_add_shaders(${arg_TARGET}): SOURCES is required")
  endif()
  if(NOT PRISM_COMMAND)
    message(FATAL_ERROR "prism_add_shaders: no `prism` program found; set PRISM_COMMAND or PRISM_EXECUTABLE")
  endif()
  if(NOT arg_OUTPUT_DIR)
    set(arg_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/shaders")
  endif()
  cmake_path(ABSOLUTE_PATH arg_OUTPUT_DIR BASE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" NORMALIZE)

  set(flags)
  if(arg_TARGETS)
    list(JOIN arg_TARGETS "," t)
    list(APPEND flags --targets "${t}")
  endif()
  if(arg_CODEGEN)
    list(JOIN arg_CODEGEN "," c)
    list(APPEND flags --codegen "${c}")
  endif()
  if(arg_OPTIMIZE AND NOT arg_OPTIMIZE STREQUAL "O0")
    list(APPEND flags "-${arg_OPTIMIZE}")
  endif()
  foreach(d IN LISTS arg_DEFINES)
    list(APPEND flags -D "${d}")
  endforeach()
  foreach(i IN LISTS arg_INCLUDE_DIRS)
    cmake_path(ABSOLUTE_PATH i BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" NORMALIZE OUTPUT_VARIABLE ia)
    list(APPEND flags -I "${ia}")
  endforeach()

  # Stage files with one stem (lit.vert + lit.frag, lit.vs + lit.fs) are one source: one command with
  # every file as input, as `prism compile lit.vert lit.frag` takes them.
  set(units)
  foreach(src IN LISTS arg_SOURCES)
    cmake_path(ABSOLUTE_PATH src BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" NORMALIZE OUTPUT_VARIABLE src_abs)
    cmake_path(GET src_abs EXTENSION LAST_ONLY ext)
    string(TOLOWER "${ext}" ext)
    if(ext MATCHES "^\\.(vert|frag|comp|geom|vs|fs|gs|vsh|fsh)$")
      cmake_path(REMOVE_EXTENSION src_abs LAST_ONLY OUTPUT_VARIABLE unit)
    else()
      set(unit "${src_abs}")
    endif()
    string(MD5 key "${unit}")
    if(NOT key IN_LIST units)
      list(APPEND units "${key}")
      set(_prism_files_${key})
      set(_prism_names_${key})
    endif()
    list(APPEND _prism_files_${key} "${src_abs}")
    list(APPEND _prism_names_${key} "${src}")
  endforeach()

  set(outputs)
  foreach(key IN LISTS units)
    list(GET _prism_files_${key} 0 first)
    cmake_path(GET first STEM LAST_ONLY stem)
    set(out_dir "${arg_OUTPUT_DIR}/${stem}")
    set(manifest "${out_dir}/manifest.json")
    set(depfile "${arg_OUTPUT_DIR}/${stem}.d")
    list(JOIN _prism_names_${key} " + " names)
    add_custom_command(
      OUTPUT "${manifest}"
      COMMAND ${PRISM_COMMAND} compile ${_prism_files_${key}} -o "${out_dir}" --depfile "${depfile}" -q ${flags}
      DEPENDS ${_prism_files_${key}}
      DEPFILE "${depfile}"
      COMMENT "prism: compiling ${names}"
      VERBATIM)
    list(APPEND outputs "${manifest}")
  endforeach()

  if(arg_ALL)
    add_custom_target(${arg_TARGET} ALL DEPENDS ${outputs})
  else()
    add_custom_target(${arg_TARGET} DEPENDS ${outputs})
  endif()
  set(${arg_TARGET}_OUTPUTS ${outputs} PARENT_SCOPE)
  set(${arg_TARGET}_OUTPUT_DIR "${arg_OUTPUT_DIR}" PARENT_SCOPE)
endfunction()
