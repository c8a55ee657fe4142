# bin/prepare in bad environments (fake ones, built in a scratch folder)
foreach(c foundation noApt notRoot userEnv)
  add_test(NAME foundation.prepare.${c} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkPrepare ${c})
endforeach()

labelQuickTests()
