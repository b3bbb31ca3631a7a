# The NLopt backends ("nlopt-lbfgs", "nlopt-slsqp", "nlopt-tnewton"), exported as screwik::nlopt.
add_library(screwik_nlopt src/nlopt_backend.cpp)
add_library(screwik::nlopt ALIAS screwik_nlopt)
set_target_properties(screwik_nlopt PROPERTIES EXPORT_NAME nlopt OUTPUT_NAME screwik_nlopt)
target_include_directories(screwik_nlopt PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(screwik_nlopt PUBLIC screwik::core PRIVATE NLopt::nlopt)
target_compile_options(screwik_nlopt PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

screwik_install_component(nlopt TARGETS screwik_nlopt REQUIRES core LINK_ONLY_PACKAGES NLopt)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
