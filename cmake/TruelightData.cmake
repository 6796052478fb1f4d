# truelight's data files: what the binary reads at run time, found through the data_dir library
# (data_dir/include/truelight/data_dir/data_dir.hpp) and never through a path compiled in.
# One list, TRUELIGHT_DATA_PATHS, gives both the installed share/truelight/ and the build tree's
# share/truelight/ (links into the source tree, so that an edited shader or scene is read
# without a rebuild). Under both folders the layout is the source tree's, so that the relative
# paths inside suites (../../scenes/...) and sweep configurations (../../tests/mutants/...) hold.
include(GNUInstallDirs)

set(TRUELIGHT_DATA_PATHS
    raster_gl/shaders           # the rasterizer's shader set (the default of --shaders)
    shared_shading/glsl         # the lighting, #included by every shader set
    scenes/street               # the course's street
    scenes/focused              # the focused scenes
    scenes/probes               # grade's probe scenes and probe set
    scenes/textures             # the scenes' textures and skyboxes
    tests/suite                 # the gate's suites and thresholds (the default of --suite)
    tests/mutants/gouraud       # the per-vertex method the sweep configurations chart
    sweeps/configs              # the sweep configurations
    sweeps/charts.py)           # the sweep's charts (python3-matplotlib)

foreach(dir BINDIR DATADIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${dir}}")
    message(FATAL_ERROR "CMAKE_INSTALL_${dir} must be relative to the prefix (it is "
                        "${CMAKE_INSTALL_${dir}}): truelight finds its data from its own location")
  endif()
endforeach()
set(TRUELIGHT_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/truelight")
# The data folder as seen from the binary's folder: ../share/truelight for the usual layout.
file(RELATIVE_PATH TRUELIGHT_DATA_FROM_BIN "/prefix/${CMAKE_INSTALL_BINDIR}"
     "/prefix/${TRUELIGHT_INSTALL_DATADIR}")
# Build-tree executables that read data sit one folder below the build folder (apps/truelight,
# raster_gl/raster_gl_test, ...): their ../share/truelight is the build folder's.
if(NOT TRUELIGHT_DATA_FROM_BIN MATCHES "^\\.\\./[^.]")
  message(FATAL_ERROR "truelight's data folder must be one folder above the binaries' "
                      "(CMAKE_INSTALL_BINDIR one level deep), not ${TRUELIGHT_DATA_FROM_BIN}")
endif()
string(REGEX REPLACE "^\\.\\./" "" build_relative "${TRUELIGHT_DATA_FROM_BIN}")
set(TRUELIGHT_BUILD_DATADIR "${CMAKE_BINARY_DIR}/${build_relative}")

# The marker file that tells truelight a folder is its data folder (data_dir.hpp).
set(marker_text "truelight ${PROJECT_VERSION} data files (see README.md, Installing)\n")
file(CONFIGURE OUTPUT "${TRUELIGHT_BUILD_DATADIR}/truelight-data" CONTENT "${marker_text}")

foreach(path IN LISTS TRUELIGHT_DATA_PATHS)
  set(source "${PROJECT_SOURCE_DIR}/${path}")
  if(NOT EXISTS "${source}")
    message(FATAL_ERROR "cmake/TruelightData.cmake: the data path ${path} is not in the source tree")
  endif()
  get_filename_component(parent "${path}" DIRECTORY)
  set(link "${TRUELIGHT_BUILD_DATADIR}/${path}")
  file(MAKE_DIRECTORY "${TRUELIGHT_BUILD_DATADIR}/${parent}")
  if(IS_SYMLINK "${link}")
    file(READ_SYMLINK "${link}" target)
  else()
    set(target "")
  endif()
  if(NOT target STREQUAL source)
    file(REMOVE "${link}")
    file(CREATE_LINK "${source}" "${link}" SYMBOLIC)
  endif()

  if(IS_DIRECTORY "${source}")
    install(DIRECTORY "${source}" DESTINATION "${TRUELIGHT_INSTALL_DATADIR}/${parent}"
            COMPONENT truelight PATTERN "__pycache__" EXCLUDE)
  else()
    install(FILES "${source}" DESTINATION "${TRUELIGHT_INSTALL_DATADIR}/${parent}"
            COMPONENT truelight)
  endif()
endforeach()
install(FILES "${TRUELIGHT_BUILD_DATADIR}/truelight-data" DESTINATION "${TRUELIGHT_INSTALL_DATADIR}"
        COMPONENT truelight)
