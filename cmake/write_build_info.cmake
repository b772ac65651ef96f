# Run at every build (cmake -P): writes build_info.h with the current git revision. configure_file
# leaves the file untouched when nothing changed, so nothing recompiles needlessly.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE SDA_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SDA_GIT_REVISION)
  set(SDA_GIT_REVISION unknown)
elseif(dirty)
  string(APPEND SDA_GIT_REVISION "-modified")
endif()
configure_file(${SOURCE_DIR}/cmake/build_info.h.in ${OUTPUT} @ONLY)
