# The module layering the design rests on ("share definitions, never the pipeline"): the two
# renderers share only the scene and the lighting (and the images they return), never each
# other's code and never the comparison. Checked at configure time over every target's link
# libraries, direct and transitive, so that a dependency that breaks the rule stops the build.

# truelight_link_closure(TARGET OUT): every target TARGET links, directly or transitively.
function(truelight_link_closure target out)
  set(seen "")
  set(queue ${target})
  while(queue)
    list(POP_FRONT queue current)
    if(NOT TARGET ${current})
      continue()
    endif()
    get_target_property(aliased ${current} ALIASED_TARGET)
    if(aliased)
      set(current ${aliased})
    endif()
    get_target_property(type ${current} TYPE)
    set(deps "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(direct ${current} LINK_LIBRARIES)
      if(direct)
        list(APPEND deps ${direct})
      endif()
    endif()
    get_target_property(iface ${current} INTERFACE_LINK_LIBRARIES)
    if(iface)
      list(APPEND deps ${iface})
    endif()
    foreach(dep IN LISTS deps)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
      if(TARGET ${dep} AND NOT dep IN_LIST seen)
        list(APPEND seen ${dep})
        list(APPEND queue ${dep})
      endif()
    endforeach()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

# truelight_forbid_links(TARGET FORBIDDEN...): a fatal error if TARGET reaches any of FORBIDDEN.
function(truelight_forbid_links target)
  truelight_link_closure(${target} closure)
  foreach(forbidden IN LISTS ARGN)
    if(forbidden IN_LIST closure)
      message(FATAL_ERROR "${target} depends on ${forbidden}: the renderers share only scenes, "
                          "shared_shading and images (docs/ARCHITECTURE.md)")
    endif()
  endforeach()
endfunction()

function(truelight_check_layering)
  truelight_forbid_links(rt_reference raster_gl reports sweeps)
  truelight_forbid_links(raster_gl rt_reference reports sweeps)
  truelight_forbid_links(files images scenes shared_shading raster_gl rt_reference reports sweeps)
  truelight_forbid_links(png_reading files images scenes shared_shading raster_gl rt_reference reports
                         sweeps)
  truelight_forbid_links(images scenes shared_shading raster_gl rt_reference reports sweeps)
  truelight_forbid_links(scenes raster_gl rt_reference reports sweeps images)
  truelight_forbid_links(data_dir scenes shared_shading images raster_gl rt_reference reports sweeps)
  # grading judges what apps rendered: it reaches neither renderer (nor sweeps, which does).
  truelight_forbid_links(grading raster_gl rt_reference sweeps)
endfunction()
