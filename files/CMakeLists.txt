# files: how truelight reads its own input files and writes every output: bounded reads and
# strict JSON, safe file names and text, atomic private writes, staged folders, and the cleanup
# of an interrupted command (its temporaries, its children) on SIGINT, SIGTERM and SIGHUP. It sits
# at the bottom, below images: it knows no image, scene or report.
add_library(files STATIC
  src/atomic_file.cpp
  src/bounded_read.cpp
  src/interrupt_cleanup.cpp
  src/safe_names.cpp
  src/safe_text.cpp
  src/signal_handling.cpp
  src/staged_folder.cpp
  src/strict_json.cpp)
target_include_directories(files PUBLIC include)
target_link_libraries(files PUBLIC nlohmann_json::nlohmann_json PRIVATE Threads::Threads
                                   truelight_warnings)

# The test helpers the tests of files, images and scenes share (a private folder per test).
add_library(truelight_test_support INTERFACE)
target_include_directories(truelight_test_support INTERFACE tests/support)

truelight_add_test(files_test LABEL cpu
                   SOURCES tests/atomic_file_test.cpp tests/bounded_read_test.cpp
                           tests/safe_names_test.cpp tests/safe_text_test.cpp
                           tests/staged_folder_test.cpp tests/strict_json_test.cpp
                   LIBS files truelight_test_support)
