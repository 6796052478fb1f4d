# data_dir: where truelight's data files are at run time (the installed share/truelight, or the
# build tree's links into the source tree; cmake/TruelightData.cmake). Below every module.
add_library(data_dir STATIC src/data_dir.cpp)
target_include_directories(data_dir PUBLIC include)
target_compile_definitions(data_dir PRIVATE TRUELIGHT_DATA_FROM_BIN="${TRUELIGHT_DATA_FROM_BIN}")
target_link_libraries(data_dir PRIVATE truelight_warnings)

truelight_add_test(data_dir_test LABEL cpu SOURCES tests/data_dir_test.cpp LIBS data_dir)
if(TARGET data_dir_test)
  list(JOIN TRUELIGHT_DATA_PATHS "|" data_paths)
  target_compile_definitions(data_dir_test PRIVATE TRUELIGHT_DATA_PATHS="${data_paths}"
                                                   TRUELIGHT_DATA_FROM_BIN="${TRUELIGHT_DATA_FROM_BIN}")
endif()
