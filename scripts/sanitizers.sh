#!/usr/bin/env bash
# Test programs under the sanitizers (docs/testing.md#sanitizers), each tree building only what
# it runs:
#   asan  the module tests below under AddressSanitizer, LeakSanitizer and
#         UndefinedBehaviorSanitizer, in build-asan/ (CMake preset asan);
#   tsan  the concurrency tests under ThreadSanitizer, in build-tsan/ (preset tsan).
# A sanitizer report fails the test that produced it, and so this script. scripts/test.sh runs it
# after the normal suite; alone: `bash scripts/sanitizers.sh [asan|tsan]` (no argument: both).
set -euo pipefail
cd "$(dirname "$0")/.."
which=${1:-all}
case "$which" in all | asan | tsan) ;; *) echo "usage: $0 [asan|tsan]" >&2; exit 2 ;; esac
jobs=$(nproc)

# What runs under ASan+UBSan: the tests of common, hardware and api, core's tests that link only
# minder::core (minder_tests_core_own), with the device simulators they start, and the server's and
# mqtt's programs below. Those need the server's libraries in this tree (96 compiles, more than the
# programs themselves cost: docs/testing.md#sanitizers), and the list holds the ones on parsing and
# memory: the config store and its merge patches, hashed tokens and the devices section; the
# gallery on SQLite and the image header reader; the session recorder and the reader of a cut
# recording; the frame path and the control loop; faces paired with laser people; the routes
# through a running application (every operation × token, the limits and bad requests, the request
# guards, people and their samples, multipart uploads, the WebSocket stream, the system
# endpoints); and the MQTT bridge's URL parser, messages and broker sessions.
asan_server_tests=(test_server_config test_server_config_tokens test_server_device_config
                   test_server_gallery_store test_server_gallery_strangers test_server_image_header
                   test_server_session_recorder test_server_recording_cut test_server_frame_path
                   test_server_control_loop test_server_person_identities test_server_api_access
                   test_server_api_limits test_server_api_people test_server_api_request_guards
                   test_server_api_sample_uploads test_server_api_stream test_server_api_system
                   test_mqtt_broker_url test_mqtt_bridge_messages test_mqtt_bridge_broker)
# Not under ASan, each for its reason: the tests that start minderd or minder-eval (test_minderd_*,
# the replay and eval tests: 19 more compiles for the two executables); the people service's and the
# laser people's tests and the simulated runs on minder::eval (20 more compiles); and the server's
# other unit and API programs, for CI's time (each program costs about 25 CPU s to build under
# ASan; the list above is the part of them that fits beside the normal build). The normal tree runs
# them all; any of them runs here by hand (docs/testing.md#sanitizers).
asan_targets=(minder_tests_common minder_tests_hardware minder_tests_api minder_tests_core_own minder-devsim
              "${asan_server_tests[@]}")
# Left out under ASan (a ctest -E regex over test names), each for its reason:
#   FusedOneFacePhotos.FindsTheCentredFaceInLfwPhotos  the fused detector over the LFW photo sweep
#     of the shared data, an evaluation-sized run: under ASan it outlasts the per-test limit
#     (300 s); the normal tree runs it, and its small sibling (the ATT crops) runs here.
#   ApiStream.ASlowReaderDoesNotSlowTheCoreOrOtherClients  asserts that the perception core keeps
#     up with a 15 fps source (at least 90 % of the frames processed); ASan's slowdown puts the
#     pipeline over that frame interval (about 70 ms of tracking a frame beside the other tests,
#     61 of 90 frames processed). No ASan report; the normal tree runs it, and the other stream
#     tests run here.
asan_excluded='^(FusedOneFacePhotos\.FindsTheCentredFaceInLfwPhotos|ApiStream\.ASlowReaderDoesNotSlowTheCoreOrOtherClients)$'
# The concurrency tests: threads, strands and devices against each other — the holder every
# thread-shared snapshot is published through (common's shared_holder), the device link engine
# and the safety watchdog (devices), the drivers over ptys and against garbage and stalls, the
# recording ports, the API's HTTP and WebSocket sessions; the perception loop of the running
# application with its broadcaster and WebSocket clients (api_stream), the control loop over the
# simulated devices (its watchdog, e-stop and stall handling on the devices' strands), the session
# recorder's writer strand, the frame path's model hand-over between frames, the gallery's
# background queue, the people service on a simulated laser; the control loop through the API
# (api_control) and in the simulated room (sim_closed_loop), enrolment and retraining on the
# gallery's queue beside the running perception loop (api_people), and the MQTT bridge against a
# broker, alone and in the running application (mqtt's bridge_broker and app_mqtt).
tsan_tests=(test_common_shared_holder test_hardware_devices test_hardware_ptz_driver
            test_hardware_laser_driver test_hardware_motor_driver test_hardware_sonar_driver
            test_hardware_record_ports test_hardware_line_faults test_api_http_session
            test_api_ws_session test_server_control_loop test_server_session_recorder
            test_server_frame_path test_server_background_queue test_server_people_service
            test_server_api_stream test_server_api_control test_server_sim_closed_loop
            test_server_api_people test_mqtt_bridge_broker test_mqtt_app_mqtt)
# Left out under TSan:
#   test_server_pipeline_threads  compares results on one and two OpenCV threads, so it runs
#     OpenCV's pool, whose hand-overs (oneTBB, not instrumented) TSan cannot see: every loop body's
#     result is reported as a race against the worker that wrote it (docs/testing.md#sanitizers).
#     The normal tree runs it.
#   test_server_replay  runs whole recordings through minderd and minder-eval processes, each
#     within 90 to 120 s; TSan's slowdown of the whole pipeline puts them past those bounds on a
#     loaded 2-core machine (no TSan report in the runs that finished). It would also need minderd
#     and minder-eval in this tree (21 more compiles). The normal tree runs it.
# and (a ctest -E regex over test names):
#   PeopleServiceTest.BodyAppearanceKeepsTheIdentityPastTheFacesHold  feeds a frame with its image
#     every millisecond, and the service queues each frame's work (with the frame's body
#     appearance) on its strand; under TSan the face's identity is not reported within the test's
#     10 s bound. No TSan report; the normal tree runs it.
#   ApiStream.ASlowReaderDoesNotSlowTheCoreOrOtherClients  asserts that the perception core keeps
#     up with a 15 fps source (at least 90 % of the frames processed); TSan's slowdown puts the
#     pipeline over that frame interval (about 110 ms a frame beside the other tests). No TSan
#     report; the normal tree runs it, and the other stream tests run here.
tsan_excluded='^(PeopleServiceTest\.BodyAppearanceKeepsTheIdentityPastTheFacesHold|ApiStream\.ASlowReaderDoesNotSlowTheCoreOrOtherClients)$'

# halt_on_error stops a test at its first report, so a failing test's output ends with it; the
# -g1 line tables of the presets put file:line into each stack frame.
export ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:detect_stack_use_after_return=1:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# scripts/tsan.supp lists the reports that lie wholly inside a third-party library, each with its
# reason.
export TSAN_OPTIONS=second_deadlock_stack=1:halt_on_error=1:suppressions=$PWD/scripts/tsan.supp

# Each tree holds only the test programs built for it, so the module labels select just those. The
# tree's targets are built as one goal (minder_tests_selection, tests/CMakeLists.txt), in parallel.
run_tree() {  # PRESET EXCLUDED-REGEX TARGET...
  local preset=$1 excluded=$2
  shift 2
  local selection
  selection=$(IFS=';'; echo "$*")
  cmake --preset "$preset" -DMINDER_TEST_SELECTION="$selection"
  cmake --build "build-$preset" -j"$jobs" --target minder_tests_selection
  ctest --test-dir "build-$preset" -L '^(common|core|hardware|api|server|mqtt)$' ${excluded:+-E "$excluded"} \
    --output-on-failure -j"$jobs" --timeout 900
}

if [[ $which == all || $which == asan ]]; then
  run_tree asan "$asan_excluded" "${asan_targets[@]}"
fi
if [[ $which == all || $which == tsan ]]; then
  run_tree tsan "$tsan_excluded" "${tsan_tests[@]}"
fi
