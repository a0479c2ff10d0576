# The layering, enforced on the link graph (docs/architecture.md, "Layers"):
#
#   common -> dataset -> sim | vision | learning -> experiments, report -> apps
#
# softbench_check_layering() walks LINK_LIBRARIES and INTERFACE_LINK_LIBRARIES of each guarded
# library recursively (through aliases, $<LINK_ONLY:...> and imported targets) and stops the
# configure with FATAL_ERROR listing every forbidden dependency, with the chain of links that reaches
# it. Call it once, after every target is defined (the end of the top-level CMakeLists.txt). The
# include side of the same rules is tests/layering_test.sh (ctest `layering_includes`).

# _softbench_layering_items(OUT ITEM): the link items named by one LINK_LIBRARIES entry, generator
# expressions unwrapped ($<LINK_ONLY:a>, $<$<CONFIG:X>:a;b> -> a, b); directory markers (::@...) and
# linker flags other than -l dropped.
function(_softbench_layering_items out item)
  set(items "")
  if(item MATCHES "^::@")
    # Directory-scope markers that target_link_libraries adds from another directory.
  elseif(item MATCHES "^\\$<")
    # What follows the expression's last single ':' ("$<LINK_ONLY:a::b>" -> "a::b"), without '>'s.
    string(REGEX REPLACE "^.*[^:]:([^:].*)$" "\\1" inner "${item}")
    string(REGEX REPLACE ">+$" "" inner "${inner}")
    string(REPLACE "," ";" inner "${inner}")
    foreach(i IN LISTS inner)
      if(NOT i STREQUAL "" AND NOT i MATCHES "[<>$]")
        list(APPEND items "${i}")
      endif()
    endforeach()
  elseif(item MATCHES "^-l(.+)$")
    list(APPEND items "${CMAKE_MATCH_1}")
  elseif(NOT item MATCHES "^-")
    # The tail of a generator expression split at a ';' ("b>") loses its '>'s.
    string(REGEX REPLACE ">+$" "" item "${item}")
    list(APPEND items "${item}")
  endif()
  set(${out} "${items}" PARENT_SCOPE)
endfunction()

# _softbench_layering_walk(ROOT FORBIDDEN_REGEX RULE): appends to _softbench_layering_errors (in the
# caller's scope) one line per forbidden item reachable from ROOT. FORBIDDEN_REGEX is matched against
# the lower-cased item, its alias-resolved target name and, for a file, its path.
function(_softbench_layering_walk root forbidden rule)
  set(errors "${_softbench_layering_errors}")
  if(NOT TARGET ${root})
    list(APPEND errors "  ${root}: no such target (renamed? update cmake/SoftbenchLayering.cmake)")
    set(_softbench_layering_errors "${errors}" PARENT_SCOPE)
    return()
  endif()
  set(queue ${root})
  set(seen ${root})
  string(MAKE_C_IDENTIFIER "${root}" root_id)
  set(chain_${root_id} "${root}")
  while(queue)
    list(POP_FRONT queue node)
    string(MAKE_C_IDENTIFIER "${node}" node_id)
    set(node_chain "${chain_${node_id}}")
    # A non-imported target's own links (PRIVATE included) and what it passes on; an imported one
    # only says what it passes on.
    get_target_property(imported ${node} IMPORTED)
    set(links "")
    foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
      if(property STREQUAL "LINK_LIBRARIES" AND imported)
        continue()
      endif()
      get_target_property(value ${node} ${property})
      if(value)
        list(APPEND links ${value})
      endif()
    endforeach()
    foreach(entry IN LISTS links)
      _softbench_layering_items(items "${entry}")
      foreach(item IN LISTS items)
        set(name "${item}")
        if(TARGET ${item})
          get_target_property(aliased ${item} ALIASED_TARGET)
          if(aliased)
            set(name "${aliased}")
          endif()
        endif()
        string(TOLOWER "${entry} ${item} ${name}" haystack)
        if(haystack MATCHES "${forbidden}")
          list(APPEND errors "  ${node_chain} -> ${item}\n    offending edge: ${node} -> ${item}\n    rule: ${rule}")
        elseif(TARGET ${name} AND NOT name IN_LIST seen)
          list(APPEND seen ${name})
          list(APPEND queue ${name})
          string(MAKE_C_IDENTIFIER "${name}" name_id)
          set(chain_${name_id} "${node_chain} -> ${item}")
        endif()
      endforeach()
    endforeach()
  endwhile()
  list(REMOVE_DUPLICATES errors)
  set(_softbench_layering_errors "${errors}" PARENT_SCOPE)
endfunction()

function(softbench_check_layering)
  set(_softbench_layering_errors "")
  set(sim_or_mujoco "(^|[^a-z])softbench(_|::)sim($|[^a-z_])|mujoco")
  # Below the simulator: these run on real recordings, built and tested without MuJoCo.
  foreach(lib softbench_dataset softbench_video_decode softbench_vision softbench_learning)
    _softbench_layering_walk(${lib} "${sim_or_mujoco}"
      "dataset/, vision/ and learning/ (and video_decode) never link softbench_sim or MuJoCo")
  endforeach()
  # Nor does any of them link the layers that combine them (experiments/, report/).
  foreach(lib softbench_dataset softbench_video_decode softbench_vision softbench_learning)
    _softbench_layering_walk(${lib} "(^|[^a-z])softbench(_|::)(experiments|report)($|[^a-z_])"
      "dataset/, vision/ and learning/ never link a layer above them (experiments/, report/)")
  endforeach()
  # vision and learning are siblings: neither links the other.
  _softbench_layering_walk(softbench_vision "(^|[^a-z])softbench(_|::)learning($|[^a-z_])"
    "vision/ never links learning/ (vision and learning are siblings)")
  _softbench_layering_walk(softbench_learning "(^|[^a-z])softbench(_|::)(vision|video_decode)($|[^a-z_])"
    "learning/ never links vision/ (vision and learning are siblings)")
  # The dataset contract sits under every consumer of it.
  _softbench_layering_walk(softbench_dataset "(^|[^a-z])softbench(_|::)(vision|video_decode|learning)($|[^a-z_])"
    "dataset/ never links sim/, vision/ or learning/")
  # geometry sits on common alone (every layer above it measures contours with it).
  _softbench_layering_walk(softbench_geometry "(^|[^a-z])softbench(_|::)(dataset|sim|vision|video_decode|learning|experiments|report)($|[^a-z_])|mujoco"
    "geometry/ links common/ only (it is under dataset/ and everything above it)")
  # common is the floor: it links no other softbench library.
  _softbench_layering_walk(softbench_common "(^|[^a-z])softbench(_|::)(geometry|dataset|sim|vision|video_decode|learning|experiments|report)($|[^a-z_])|mujoco"
    "common/ is the bottom layer: it links no other softbench library")
  if(_softbench_layering_errors)
    list(JOIN _softbench_layering_errors "\n" text)
    message(FATAL_ERROR "Layering violated (docs/architecture.md, \"Layers\"):\n${text}")
  endif()
endfunction()
