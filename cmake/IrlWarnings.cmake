# One set of warnings (and sanitizers) for every target of the project.
function(irl_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wcast-align -Wunused -Woverloaded-virtual)
  # GCC 12 reports false -Wrestrict positives inside std::string's operator+ at -O2
  # and above (GCC bug 105329).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(IRL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(IRL_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${IRL_SANITIZE} -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${IRL_SANITIZE})
    # GCC's sanitizer instrumentation makes -Wmaybe-uninitialized report false
    # positives inside std::variant and std::optional.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
  endif()
endfunction()
