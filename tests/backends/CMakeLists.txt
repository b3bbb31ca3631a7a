# The conformance suite over every backend this build has.
screwik_add_test(backends_conformance_test BUILTIN_BACKENDS SOURCES backend_conformance_test.cpp
  LIBS screwik_backend_conformance)
