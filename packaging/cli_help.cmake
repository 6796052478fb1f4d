# Reads the truelight command's help texts (its CLI11 --help) for the generators of the man page
# (man_page.cmake) and the bash completion (bash_completion.cmake), so that both follow the
# command's options instead of a hand-kept copy. TRUELIGHT names the binary; it is run through
# PATH as plain `truelight`, so that no build path shows in the texts.

# truelight_help(OUT [WORDS...]): the help text of `truelight WORDS... --help`.
function(truelight_help out)
  get_filename_component(bin_dir "${TRUELIGHT}" DIRECTORY)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env "PATH=${bin_dir}:$ENV{PATH}"
                          truelight ${ARGN} --help
                  OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "truelight ${ARGN} --help exited ${rc}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# truelight_help_lines(OUT TEXT SECTION): the lines of SECTION ("Options", "Subcommands",
# "Positionals") in a help TEXT, semicolons replaced by commas (the lines become a CMake list).
function(truelight_help_lines out text section)
  string(REPLACE ";" "," text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  set(inside OFF)
  set(result "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^[A-Za-z].*:$")
      set(inside OFF)
      if(line STREQUAL "${section}:")
        set(inside ON)
      endif()
    elseif(inside AND line STREQUAL "")
      set(inside OFF)
    elseif(inside)
      list(APPEND result "${line}")
    endif()
  endforeach()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

# truelight_subcommands(OUT TEXT): the subcommand names a help TEXT lists.
function(truelight_subcommands out text)
  truelight_help_lines(lines "${text}" "Subcommands")
  set(result "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^  ([a-z][a-z0-9-]*)( |$)")
      list(APPEND result "${CMAKE_MATCH_1}")
    endif()
  endforeach()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

# truelight_command_paths(OUT): every command path, `truelight` itself as "" and subcommands
# joined by "/" ("gate", "scene", "scene/info", ...), found by walking the help texts.
function(truelight_command_paths out)
  set(result "")
  set(queue "<root>")
  while(queue)
    list(POP_FRONT queue path)
    list(APPEND result "${path}")
    set(words "")
    if(NOT path STREQUAL "<root>")
      string(REPLACE "/" ";" words "${path}")
    endif()
    truelight_help(text ${words})
    truelight_subcommands(subs "${text}")
    foreach(sub IN LISTS subs)
      if(path STREQUAL "<root>")
        list(APPEND queue "${sub}")
      else()
        list(APPEND queue "${path}/${sub}")
      endif()
    endforeach()
  endwhile()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()
