# stiffx_target_defaults(<target>): warnings, sanitizers and include root for one stiffx target.
function(stiffx_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(STIFFX_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${STIFFX_ROOT}>)
endfunction()

if(STIFFX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
