# Writes truelight's bash completion (cmake -P, at build time) from the command's help texts:
# the subcommands, every subcommand's options, the choices of options that have them ({deg,rad}),
# file names for the values of TEXT options and for positional arguments.
# -D: TRUELIGHT (the binary), TEMPLATE (truelight.bash.in), OUTPUT.
include("${CMAKE_CURRENT_LIST_DIR}/cli_help.cmake")

truelight_command_paths(paths)
set(tables "")
set(choices "")
foreach(path IN LISTS paths)
  set(words "")
  set(key "")
  if(NOT path STREQUAL "<root>")
    string(REPLACE "/" ";" words "${path}")
    set(key "/${path}")
  endif()
  truelight_help(text ${words})
  truelight_subcommands(subs "${text}")
  truelight_help_lines(lines "${text}" "Options")
  set(options "")
  set(file_valued "")
  set(other_valued "")
  foreach(line IN LISTS lines)
    # "  -h,--help   ...", "  --out TEXT REQUIRED", "  --spot-angle-units TEXT:{deg,rad}=deg"
    if(NOT line MATCHES "^  ((-[A-Za-z0-9],)?--[A-Za-z0-9-]+)( ([A-Z]+)(:{([^}]*)})?)?")
      continue()
    endif()
    set(names "${CMAKE_MATCH_1}")
    set(type "${CMAKE_MATCH_4}")
    set(values "${CMAKE_MATCH_6}")
    string(REPLACE "," " " names "${names}")
    list(APPEND options "${names}")
    if(values)
      string(REPLACE "," " " values "${values}")
      foreach(name IN ITEMS ${names})
        string(APPEND choices "    \"${key} ${name}\") COMPREPLY=($(compgen -W \"${values}\" -- \"$cur\")); return ;;\n")
      endforeach()
    elseif(type STREQUAL "TEXT")
      list(APPEND file_valued "${names}")
    elseif(type)
      list(APPEND other_valued "${names}")
    endif()
  endforeach()
  list(JOIN subs " " subs)
  list(JOIN options " " options)
  list(JOIN file_valued " " file_valued)
  list(JOIN other_valued " " other_valued)
  string(APPEND tables "    \"${key}\")\n"
                       "      subcommands=\"${subs}\"\n"
                       "      options=\"${options}\"\n"
                       "      file_valued=\"${file_valued}\"\n"
                       "      other_valued=\"${other_valued}\"\n"
                       "      ;;\n")
endforeach()
set(TRUELIGHT_COMPLETION_TABLES "${tables}")
set(TRUELIGHT_COMPLETION_CHOICES "${choices}")
configure_file("${TEMPLATE}" "${OUTPUT}" @ONLY)
