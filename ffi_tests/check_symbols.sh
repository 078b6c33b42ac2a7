#!/bin/sh
# The shared library exports only sik_ symbols, all the documented ones, and has its SONAME.
# Usage: check_symbols.sh LIBRARY EXPECTED_SONAME
set -eu
library=$1
soname=$2
exported=$(nm -D --defined-only "$library" | awk '{print $3}' | sort)
others=$(printf '%s\n' "$exported" | grep -v '^sik_' || true)
if [ -n "$others" ]; then
    echo "exported symbols without the sik_ prefix:"; printf '%s\n' "$others"; exit 1
fi
for name in sik_options_default sik_solver_new sik_solver_new_from_table sik_solver_free \
            sik_solver_evaluate sik_solver_evaluate_batch sik_solver_evaluate_arm_batch sik_solver_evaluate_arm sik_solver_evaluate_direction sik_solver_joint_angles sik_axes_convert_quat sik_axes_convert_vec3 sik_axes_convert_pose sik_last_error_message sik_status_name sik_version; do
    printf '%s\n' "$exported" | grep -qx "$name" || { echo "missing export: $name"; exit 1; }
done
actual=$(readelf -d "$library" | sed -n 's/.*Library soname: \[\(.*\)\].*/\1/p')
[ "$actual" = "$soname" ] || { echo "SONAME is '$actual', expected '$soname'"; exit 1; }
echo "symbols: $(printf '%s\n' "$exported" | wc -l) exports, all sik_; SONAME $actual"
