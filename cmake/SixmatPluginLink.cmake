# sixmat_plugin_link_options(<target>): a plugin library links with
# --no-undefined, so that a symbol it uses and nobody defines (a header left
# out, a function declared and never written) fails the build, naming the
# symbol, instead of the load. Not under sanitizers: their runtime comes
# with the executable, so every plugin leaves its symbols undefined.
function(sixmat_plugin_link_options target)
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    return()
  endif()
  target_link_options(${target} PRIVATE "LINKER:--no-undefined")
endfunction()
