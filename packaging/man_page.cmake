# Writes truelight's man page (cmake -P, at build time): help2man over `truelight --help`, with
# packaging/truelight.h2m (environment, files, examples) and a SUBCOMMANDS section made of every
# subcommand's own --help, then gzip as Debian installs man pages.
# -D: TRUELIGHT (the binary), HELP2MAN, VERSION, INCLUDE (truelight.h2m), WORK (a folder),
#     OUTPUT (truelight.1.gz).
include("${CMAKE_CURRENT_LIST_DIR}/cli_help.cmake")

truelight_command_paths(paths)
set(roff "[SUBCOMMANDS]\n")
foreach(path IN LISTS paths)
  if(path STREQUAL "<root>")
    continue()
  endif()
  string(REPLACE "/" ";" words "${path}")
  string(REPLACE "/" " " title "${path}")
  truelight_help(text ${words})
  # Preformatted roff: backslashes escaped, a line that starts with . or ' made plain text.
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  string(APPEND roff ".SS \"truelight ${title}\"\n.nf\n${text}.fi\n")
endforeach()
file(WRITE "${WORK}/subcommands.h2m" "${roff}")

get_filename_component(bin_dir "${TRUELIGHT}" DIRECTORY)
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env "PATH=${bin_dir}:$ENV{PATH}"
          "${HELP2MAN}" --no-info "--version-string=${VERSION}"
          "--name=checks a rasterizer's lighting against a ray-traced reference, pixel by pixel"
          "--include=${INCLUDE}" "--include=${WORK}/subcommands.h2m"
          "--output=${WORK}/truelight.1" truelight
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed (${rc})")
endif()
execute_process(COMMAND gzip -n -9 -c "${WORK}/truelight.1" OUTPUT_FILE "${OUTPUT}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gzip failed (${rc})")
endif()
