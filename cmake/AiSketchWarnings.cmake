# Warnings for the project's own targets (third-party headers are included as SYSTEM).
# AISKETCH_WERROR turns them into errors (on in .ci/run: a warning stops CI).
option(AISKETCH_WERROR "Treat the project's warnings as errors" OFF)
function(aisketch_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
  if(AISKETCH_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
