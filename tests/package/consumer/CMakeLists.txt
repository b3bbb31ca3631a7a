# A planner's view of screwik: only the installed package.
cmake_minimum_required(VERSION 3.20)
project(screwik_consumer LANGUAGES CXX)

find_package(screwik CONFIG REQUIRED)

add_executable(screwik_consumer main.cpp)
target_link_libraries(screwik_consumer PRIVATE screwik::core screwik::models screwik::backends)
# The backend libraries the installed package says it has, to print beside what it registers.
string(REPLACE ";" "," config_backends "${SCREWIK_BACKENDS}")
target_compile_definitions(screwik_consumer PRIVATE SCREWIK_CONFIG_BACKENDS="${config_backends}")
