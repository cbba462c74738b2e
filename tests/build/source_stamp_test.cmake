# The code version is the sources' hash: the stamp this build carries equals the stamp of the
# sources as they are now, and any change to one of them changes it.
#   cmake -DLIST=<stamped_sources.txt> -DSOURCE_DIR=<root> -DSTAMP=<source_stamp.cpp>
#         -DSCRIPT=<source_stamp.cmake> -DWORK=<scratch dir> -P source_stamp_test.cmake
function(stamp_of list out_var)
  execute_process(COMMAND ${CMAKE_COMMAND} -DLIST=${list} -DSOURCE_DIR=${SOURCE_DIR}
                          -DOUT=${WORK}/stamp.cpp -P ${SCRIPT} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "source_stamp.cmake failed (${rc})")
  endif()
  file(STRINGS ${WORK}/stamp.cpp line REGEX "kSourceStamp")
  set(${out_var} "${line}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
stamp_of(${LIST} now)
file(STRINGS ${STAMP} built REGEX "kSourceStamp")
if(NOT now STREQUAL built)
  message(FATAL_ERROR "the binary's stamp (${built}) is not the sources' (${now})")
endif()

# One byte more in one file: another stamp.
file(STRINGS ${LIST} files)
list(GET files 0 first)
configure_file(${first} ${WORK}/copy.h COPYONLY)
file(WRITE ${WORK}/list.txt "${WORK}/copy.h\n")
stamp_of(${WORK}/list.txt before)
file(APPEND ${WORK}/copy.h " ")
stamp_of(${WORK}/list.txt after)
if(before STREQUAL after)
  message(FATAL_ERROR "changing a source left the stamp as it was: ${before}")
endif()
message(STATUS "stamp ${now}")
