# A backend defined outside the library, passing the conformance suite.
screwik_add_test(extension_backend_test BUILTIN_BACKENDS SOURCES extension_test.cpp gauss_newton_backend.cpp
  LIBS screwik_backend_conformance)
