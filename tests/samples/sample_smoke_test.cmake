# Runs one transparency sample for a few small frames and checks what it wrote:
# exit 0, no validation message, one non-trivial PNG per frame (not a single
# colour: the scene and its glass were drawn) and a timings CSV with every frame.
# cmake -DSAMPLE=... -DWORK_DIR=... -DFRAMES=N [-DXVFB_RUN=/usr/bin/xvfb-run] -DPNG_CHECK=... -P sample_smoke_test.cmake
# With XVFB_RUN the sample opens a window on a virtual X server (--window) and
# its PNGs are the swapchain images it presented, and it resizes its window to
# 256x144 after the first frame (the swapchain is recreated: the last frame
# must have the new size); without, it runs headless and writes EXRs too.
file(REMOVE_RECURSE ${WORK_DIR})
set(args --frames ${FRAMES} --width 320 --height 180 --atmosphere off --out ${WORK_DIR})
if(XVFB_RUN)
  # -a: a free display number, so parallel tests do not collide.
  set(cmd ${XVFB_RUN} -a -s "-screen 0 640x480x24" ${SAMPLE} --window --resize 256x144 ${args})
else()
  set(cmd ${SAMPLE} ${args} --exr)
endif()
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the sample failed (${rc}): ${cmd}")
endif()
if("${out}${err}" MATCHES "\\[validation\\]")
  message(FATAL_ERROR "the sample printed validation messages")
endif()
math(EXPR last "${FRAMES} - 1")
foreach(i RANGE ${last})
  string(LENGTH "${i}" digits)
  math(EXPR pad "4 - ${digits}")
  string(REPEAT "0" ${pad} zeros)
  set(png ${WORK_DIR}/frame_${zeros}${i}.png)
  if(NOT EXISTS ${png})
    message(FATAL_ERROR "the sample did not write ${png}")
  endif()
  set(exr ${WORK_DIR}/frame_${zeros}${i}.exr)
  if(NOT XVFB_RUN AND NOT EXISTS ${exr})
    message(FATAL_ERROR "the headless sample did not write ${exr} (--exr)")
  endif()
  # Frame 0 is drawn at the start size; a windowed run's last frame at the
  # resized one; frames between may show either, as the resize lands.
  set(size 320 180)
  if(XVFB_RUN AND i EQUAL last)
    set(size 256 144)
  elseif(XVFB_RUN AND NOT i EQUAL 0)
    set(size 0 0)
  endif()
  execute_process(COMMAND ${PNG_CHECK} ${png} ${size} RESULT_VARIABLE check_rc OUTPUT_VARIABLE check_out
                  ERROR_VARIABLE check_err)
  if(NOT check_rc EQUAL 0)
    message(FATAL_ERROR "${png}: ${check_out}${check_err}")
  endif()
endforeach()
file(STRINGS ${WORK_DIR}/timings.csv lines)
list(GET lines 0 header)
if(NOT header STREQUAL "frame,pass,wall_ms")
  message(FATAL_ERROR "timings.csv header: ${header}")
endif()
set(frame_rows ${lines})
list(FILTER frame_rows INCLUDE REGEX "^[0-9]+,frame,[0-9.]+$")
list(LENGTH frame_rows n)
if(NOT n EQUAL FRAMES)
  message(FATAL_ERROR "timings.csv has ${n} frame rows, expected ${FRAMES}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
