#!/bin/sh
# Runs the replay test programs inside the replay-test image; exit status is non-zero if any fails.
set -eu
status=0
for t in test_hardware_record_ports test_server_replay_expect test_server_recording_errors test_server_replay; do
  echo "== $t"
  /build/bin/$t --gtest_brief=1 || status=1
done
exit $status
