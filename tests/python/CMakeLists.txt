# mocast_torch (python/mocast_torch) against mocast: two gloo processes train a tiny config and
# `mocast eval` opens the result, the package's models give mocast's forecasts for the committed
# checkpoints, a resumed distributed run equals a straight one, the "mirror" key mirrors, and the
# configs that name a key only mocast train honours are refused with it named.
# unittest under Debian's /usr/bin/python3, which has python3-torch; CPU only.
if(NOT MOCAST_WITH_TORCH)
  return()  # `mocast eval` and `predict` need the model plugin
endif()
set(MOCAST_TORCH_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with torch and numpy for tests/python")

set(ddp_env ${MOCAST_TEST_ENV}
  "PYTHONPATH=${CMAKE_SOURCE_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}"
  "MOCAST_BIN=$<TARGET_FILE:mocast>"
  "MOCAST_TORCH_PYTHON=${MOCAST_TORCH_PYTHON}")

foreach(test IN ITEMS TwoRanks SameForecast Resume Mirror ConfigKeys)
  string(TOLOWER "${test}" module)
  add_test(NAME ddp.${test}
    COMMAND ${MOCAST_TORCH_PYTHON} -m unittest -v test_${module}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(ddp.${test} PROPERTIES ENVIRONMENT "${ddp_env}" TIMEOUT 600)
endforeach()
