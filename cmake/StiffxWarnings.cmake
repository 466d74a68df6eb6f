# stiffx_target_defaults(<target>): warnings, sanitizers and include root for one stiffx target.
function(stiffx_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(STIFFX_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${STIFFX_ROOT}>)
endfunction()

if(STIFFX_SANITIZE)
  # Under ASan Eigen stops trusting glibc's 16-byte malloc alignment and switches to its handmade
  # aligned allocator. libgmsh (built without ASan) instantiates the same inline Eigen allocation
  # templates, and the dynamic linker binds some of its calls to ours: memory allocated one way
  # is freed the other ("attempting free on address which was not malloc()-ed" in
  # fullMatrix::luSolve). Keeping Eigen's normal glibc path makes both sides agree; Eigen's own
  # debug assert still checks the alignment of every allocation.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # The sanitizer build runs at -O1 (CMakePresets.json, preset asan). There GCC 12's
  # -Wmaybe-uninitialized fires inside libstdc++'s <regex> (std::function moved in
  # _NFA::_M_insert_subexpr_end), a false positive GCC documents for instrumented code; the
  # release build keeps the warning as an error.
  add_compile_options(-Wno-maybe-uninitialized)
endif()
