#!/bin/bash
# Run a command and print its resident memory (VmRSS) and peak (VmHWM), in kB, every 5 s,
# then its exit code. Usage: scripts/rss.sh COMMAND [ARGS...]
"$@" &
pid=$!
while kill -0 "$pid" 2>/dev/null; do
  grep -E "VmRSS|VmHWM" "/proc/$pid/status" 2>/dev/null | tr -s ' \n' ' '
  echo
  sleep 5
done
wait "$pid"
echo "exit code $?"
