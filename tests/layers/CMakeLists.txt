# The source tree against its layers (docs/ARCHITECTURE.md): no include
# from a folder to one above it or beside it, no include cycle; and the
# controller's sizes. Each checker also checks itself, on small trees and
# texts it must refuse or measure.
foreach(_check layers sizes)
  string(SUBSTRING ${_check} 0 1 _first)
  string(TOUPPER ${_first} _first)
  string(SUBSTRING ${_check} 1 -1 _rest)
  add_test(NAME Layers.${_first}${_rest}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_${_check}.py
                   ${PROJECT_SOURCE_DIR})
  add_test(NAME Layers.${_first}${_rest}CheckRefusesWhatItMust
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_${_check}.py --self-test)
endforeach()
