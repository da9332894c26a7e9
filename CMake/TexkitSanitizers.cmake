# TEXKIT_ENABLE_SANITIZERS: AddressSanitizer + UndefinedBehaviorSanitizer on every target, with
# float-cast-overflow (not part of GCC's -fsanitize=undefined: a NaN or out-of-range double
# converted to an integer).
# Any report aborts the process, so a test that triggers one fails.
if (TEXKIT_ENABLE_SANITIZERS)
  set(_texkit_san "-fsanitize=address,undefined,float-cast-overflow" "-fno-sanitize-recover=all"
    "-fno-omit-frame-pointer")
  add_compile_options(${_texkit_san})
  add_link_options(${_texkit_san})
endif ()
