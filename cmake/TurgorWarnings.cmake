# Warnings for turgor's own targets (tests, examples, benchmarks) - never for the INTERFACE target.
option(TURGOR_WARNINGS_AS_ERRORS "Treat warnings in turgor's own targets as errors" OFF)

function(turgor_set_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
      -Wno-sign-conversion)
    if(TURGOR_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()
