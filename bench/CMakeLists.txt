# Benchmarks: programs that print figures (median of several runs); not tests.
# White-box: every module's own folder, internal headers included.
foreach(folder ${RC_SOURCE_FOLDERS})
  include_directories(${CMAKE_SOURCE_DIR}/${folder})
endforeach()
include_directories(${CMAKE_CURRENT_SOURCE_DIR}) # bench.h
foreach(module engine render reports studies cli regress)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
