# What `cmake --install` and `cpack -G DEB` ship besides the binary (apps/CMakeLists.txt) and its
# data (cmake/TruelightData.cmake): a man page made by help2man from the command's --help, a bash
# completion made from the same help texts (packaging/), and the Debian package's settings. The
# package's dependencies are the Debian 12 packages dpkg-shlibdeps finds for the binary's shared
# libraries, plus what it loads or runs without linking (scripts/check-install.sh checks both).

# The man page and the completion run the binary at build time: not when it cannot run here.
if(NOT CMAKE_CROSSCOMPILING)
  find_program(HELP2MAN help2man)
  set(packaging "${PROJECT_SOURCE_DIR}/packaging")
  set(cli_help "${packaging}/cli_help.cmake")
  if(HELP2MAN)
    add_custom_command(
      OUTPUT "${CMAKE_BINARY_DIR}/truelight.1.gz"
      COMMAND "${CMAKE_COMMAND}" "-DTRUELIGHT=$<TARGET_FILE:truelight>" "-DHELP2MAN=${HELP2MAN}"
              "-DVERSION=${PROJECT_VERSION}" "-DINCLUDE=${packaging}/truelight.h2m"
              "-DWORK=${CMAKE_BINARY_DIR}" "-DOUTPUT=${CMAKE_BINARY_DIR}/truelight.1.gz"
              -P "${packaging}/man_page.cmake"
      DEPENDS truelight "${packaging}/man_page.cmake" "${packaging}/truelight.h2m" "${cli_help}"
      COMMENT "Writing the man page (help2man)")
    add_custom_target(truelight_man_page ALL DEPENDS "${CMAKE_BINARY_DIR}/truelight.1.gz")
    install(FILES "${CMAKE_BINARY_DIR}/truelight.1.gz" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
  else()
    message(STATUS "help2man not found: no man page (scripts/install-deps.sh installs it)")
  endif()

  add_custom_command(
    OUTPUT "${CMAKE_BINARY_DIR}/truelight.bash"
    COMMAND "${CMAKE_COMMAND}" "-DTRUELIGHT=$<TARGET_FILE:truelight>"
            "-DTEMPLATE=${packaging}/truelight.bash.in" "-DOUTPUT=${CMAKE_BINARY_DIR}/truelight.bash"
            -P "${packaging}/bash_completion.cmake"
    DEPENDS truelight "${packaging}/bash_completion.cmake" "${packaging}/truelight.bash.in"
            "${cli_help}"
    COMMENT "Writing the bash completion")
  add_custom_target(truelight_bash_completion ALL DEPENDS "${CMAKE_BINARY_DIR}/truelight.bash")
  install(FILES "${CMAKE_BINARY_DIR}/truelight.bash"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/bash-completion/completions" RENAME truelight)

  add_test(NAME packaging.bash_completion
           COMMAND bash "${packaging}/tests/completion_test.sh" "${CMAKE_BINARY_DIR}/truelight.bash")
  set_tests_properties(packaging.bash_completion PROPERTIES LABELS cpu)
endif()

set(TRUELIGHT_PACKAGE_MAINTAINER "truelight developers <truelight@invalid>" CACHE STRING
    "The Debian package's Maintainer field")
set(CPACK_PACKAGE_NAME truelight)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "checks a rasterizer's lighting against a ray-traced reference, pixel by pixel")
set(CPACK_PACKAGE_DESCRIPTION
    "truelight renders one scene with an OpenGL rasterizer (a TP2 shader set) and with an Embree "
    "ray caster, compares the images pixel by pixel and diagnoses the likely mistake; its gate "
    "writes JUnit, JSON and HTML reports for CI. Its reference is built for the "
    "${TRUELIGHT_RT_ISA_USED} instruction set.")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${TRUELIGHT_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Loaded or run, never linked: libGL.so.1 (libepoxy opens it for the GL functions), Mesa's EGL
# vendor library and drivers (libEGL finds them at run time; llvmpipe renders without a GPU), and
# python3 with matplotlib for the sweep's charts (`sweep --no-charts` does without).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libgl1, libgl1-mesa-dri, libegl-mesa0")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-matplotlib")
include(CPack)
