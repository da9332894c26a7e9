# TEXKIT_ENABLE_SANITIZERS: AddressSanitizer + UndefinedBehaviorSanitizer on every target.
# Any report aborts the process, so a test that triggers one fails.
if (TEXKIT_ENABLE_SANITIZERS)
  set(_texkit_san "-fsanitize=address,undefined" "-fno-sanitize-recover=all" "-fno-omit-frame-pointer")
  add_compile_options(${_texkit_san})
  add_link_options(${_texkit_san})
endif ()
