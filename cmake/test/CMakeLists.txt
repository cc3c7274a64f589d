# Install test (.ci/install.sh): a C++ consumer of the installed CMake
# package, linked once against the shared and once against the static
# library. Configure with -DCMAKE_PREFIX_PATH=PREFIX -DDC_EXPECTED_VERSION=x.y.z.
cmake_minimum_required(VERSION 3.16)
project(demcontact_consumer LANGUAGES CXX)

find_package(demcontact ${DC_EXPECTED_VERSION} CONFIG REQUIRED)
if(NOT demcontact_VERSION STREQUAL DC_EXPECTED_VERSION)
  message(FATAL_ERROR "found demcontact ${demcontact_VERSION}, expected ${DC_EXPECTED_VERSION}")
endif()

foreach(_kind shared static)
  add_executable(consumer_${_kind} consumer.cpp)
  target_compile_features(consumer_${_kind} PRIVATE cxx_std_11)
  target_compile_options(consumer_${_kind} PRIVATE -Wall -Wextra -Werror -pedantic)
  target_compile_definitions(consumer_${_kind} PRIVATE "DC_EXPECTED_VERSION=\"${DC_EXPECTED_VERSION}\"")
endforeach()
# demcontact::demcontact is the shared library unless DEMCONTACT_USE_STATIC.
target_link_libraries(consumer_shared PRIVATE demcontact::demcontact)
target_link_libraries(consumer_static PRIVATE demcontact::demcontact_static)
