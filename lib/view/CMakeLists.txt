# The viewer: scenes and frames of a model's motion, the self-contained HTML page
# (three.js from Debian's libjs-three, inlined when a page is written), and the
# WebSocket server of `myospace interactive`. The page's own script, style and markup
# (viewer.js, viewer.css, viewer_body.html) are compiled in: CMake turns them into
# viewer_assets.h in the build tree (re-run when they change).
set(myospace_view_assets viewer.js viewer.css viewer_body.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${myospace_view_assets})
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/viewer.js MYOSPACE_VIEWER_JS)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/viewer.css MYOSPACE_VIEWER_CSS)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/viewer_body.html MYOSPACE_VIEWER_BODY)
configure_file(viewer_assets.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/view/viewer_assets.h @ONLY)
if(NOT EXISTS /usr/share/javascript/three/three.min.js)
  message(WARNING "three.js (Debian libjs-three) is not installed: `myospace view` will refuse to write pages "
                  "until it is (apt-get install libjs-three)")
endif()

myospace_module(view
  SOURCES view_scene.cpp view_page.cpp websocket.cpp json_message.cpp
  DEPS myospace_sim myospace_skeleton myospace_io)
target_include_directories(myospace_view PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
