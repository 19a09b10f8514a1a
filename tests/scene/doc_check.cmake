# Script mode: fails when the committed docs/scene.md differs from what scene_doc prints.
# -DEXE=<scene_doc> -DDOC=<source>/docs/scene.md -DOUT=<scratch file> -DBUILD_DIR=<build dir>;
# with -DUPDATE=ON it rewrites DOC instead (target update_scene_doc).
if(UPDATE)
  set(OUT ${DOC})
endif()
execute_process(COMMAND ${EXE} OUTPUT_FILE ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "scene_doc failed (${rc})")
endif()
if(UPDATE)
  return()
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${DOC} RESULT_VARIABLE differs)
if(NOT differs EQUAL 0)
  message(FATAL_ERROR "docs/scene.md is not what the parameter field tables generate "
                      "(${OUT} is). Regenerate it with:\n"
                      "  cmake --build ${BUILD_DIR} --target update_scene_doc\n"
                      "and commit the result.")
endif()
