# web: the operator's live view (issue 16): an HTTP + WebSocket server (Boost.Beast, Asio in
# this folder's sources only) and the page it serves, embedded at build time from page/.
set(web_pages ${CMAKE_CURRENT_SOURCE_DIR}/page/index.html ${CMAKE_CURRENT_SOURCE_DIR}/page/app.js
              ${CMAKE_CURRENT_SOURCE_DIR}/page/app.css ${CMAKE_CURRENT_SOURCE_DIR}/page/favicon.svg)
set(web_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/assets_data.cpp)
string(REPLACE ";" "|" web_pages_arg "${web_pages}")
add_custom_command(
  OUTPUT ${web_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${web_assets_cpp} -DINPUTS=${web_pages_arg}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${web_pages} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the web page" VERBATIM)
manifold_module(web
  SOURCES action.cpp assets.cpp auth.cpp endpoint.cpp http_session.cpp json_reader.cpp
          json_writer.cpp frame.cpp map_image.cpp png.cpp server.cpp server_messages.cpp view.cpp
          view_json.cpp viewer.cpp
          ${web_assets_cpp}
  DEPS manifold::common manifold::geometry manifold::scan manifold::grid Boost::headers
       ZLIB::ZLIB Threads::Threads spdlog::spdlog)
