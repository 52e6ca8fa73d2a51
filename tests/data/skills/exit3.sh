#!/bin/sh
# Fails without a reply, with a reason on stderr and exit code 3.
cat > /dev/null
echo "example: the gripper is not calibrated" >&2
exit 3
