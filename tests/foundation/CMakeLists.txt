# bin/prepare in bad environments (fake ones, built in a scratch folder)
foreach(c foundation noApt notRoot userEnv)
  add_test(NAME foundation.prepare.${c} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkPrepare ${c})
endforeach()

# READMEs are references: no line over 160 characters (tables' rows apart)
add_test(NAME foundation.readmeLines COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkReadmeLines)

labelQuickTests()
