# The replay page in a real browser (headless chromium).
add_test(NAME Viewer.ReplayPageRendersTheArmsAndScrubs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_browser_test.sh $<TARGET_FILE:lynxstack>
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_screenshots.py)
set_tests_properties(Viewer.ReplayPageRendersTheArmsAndScrubs PROPERTIES TIMEOUT 300)
