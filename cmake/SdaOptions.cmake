# Compiler options for sdafarm's own code, carried by one interface target that every
# sdafarm target links PRIVATE, so that nothing leaks into consumers or third-party code.
option(SDA_WERROR "Treat warnings in sdafarm's code as errors" ON)
option(SDA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_library(sda_options INTERFACE)
add_library(sda::options ALIAS sda_options)
target_compile_options(sda_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough
  $<$<BOOL:${SDA_WERROR}>:-Werror>)
if(SDA_SANITIZE)
  target_compile_options(sda_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                               -fno-sanitize-recover=undefined)
  target_link_options(sda_options INTERFACE -fsanitize=address,undefined)
endif()
