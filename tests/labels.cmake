# ctest labels of the discovered GoogleTest cases (README "Tests"), by test suite; ctest includes
# this after the list of tests (rt_tests) is known. Select with `ctest -L LABEL`, leave out with
# `-LE LABEL`:
#   unit     fast checks of one part, no display or GL
#   gui      needs GL (OSMesa or EGL) or an X display (Xvfb): rt-shot, rt-preview, the presenter
#   hard     the adversarial suites of tests/hard
#   slow     a non-GUI test over 2 s on a loaded 2-core machine, and the window at a million
#            spheres (about 30 s); left out of quick local runs
#   threads  runs the worker pool: the subset CI runs under ThreadSanitizer
set(rt_gui_suites "^(Window|Shot|ShotEdit|ShotFields|PresenterGl|Preview)$")
set(rt_threads_suites "^(Progressive|Render|SceneEdit|Pick|HardScale|ParserParts|Refit|DoctorThread|ErrorTarget)$")
set(rt_slow_tests "^(RenderCli.ProgressOnATerminalOnly|SeedScenes/FastVsReference.IdenticalImages/stress_200_objects\
|SeedScenes/ErrorTargetVsReference.IdenticalImages/stress_200_objects\
|FastVsReferenceField.IdenticalImagesOnASphereField|FastVsReferenceField.IdenticalImagesFarFromTheOrigin\
|HardLimits.TwoHundredThousandObjectsParseAndRender\
|OccluderPools.BoxPoolHoldsEveryShapeItsRaysHit|OccluderPools.HullTestKeepsEveryBallThatTouchesTheHull\
|Progressive.ConvergedImageEqualsOneShot|Window.EditsOfAMillionSpheresCostWhatTheyChange)$")
foreach(test IN LISTS rt_tests)
  string(REGEX REPLACE "^([A-Za-z0-9_]+/)?([A-Za-z0-9_]+)\\..*" "\\2" suite "${test}")
  if(suite MATCHES "${rt_gui_suites}")
    set(labels gui)
  elseif(suite MATCHES "^Hard")
    set(labels hard)
  else()
    set(labels unit)
  endif()
  if(suite MATCHES "${rt_threads_suites}")
    list(APPEND labels threads)
  endif()
  if(test MATCHES "${rt_slow_tests}")
    list(APPEND labels slow)
  endif()
  set_tests_properties("${test}" PROPERTIES LABELS "${labels}")
endforeach()
