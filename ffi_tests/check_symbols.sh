#!/bin/sh
# The shared library exports only sik_ symbols, every function the header
# declares, and carries its name for the loader (the ELF SONAME, or a DLL's
# export-table name). The list of functions comes from the header itself, so
# it cannot drift from it.
# Usage: check_symbols.sh LIBRARY EXPECTED_SONAME HEADER [elf|pe]
# The binutils may be named for a cross target: NM, READELF, OBJDUMP.
set -eu
library=$1
soname=$2
header=$3
format=${4:-elf}
if [ "$format" = pe ]; then
    table=$(${OBJDUMP:-objdump} -p "$library")
    exported=$(printf '%s\n' "$table" | sed -n '/\[Ordinal\/Name Pointer\] Table/,/^$/p' |
        sed -n 's/^[[:space:]]*\[ *[0-9]*\] \(.*\)$/\1/p' | sort)
    actual=$(printf '%s\n' "$table" | sed -n 's/^Name[[:space:]]*[0-9a-f]* \(.*\)$/\1/p')
else
    exported=$(${NM:-nm} -D --defined-only "$library" | awk '{print $3}' | sort)
    actual=$(${READELF:-readelf} -d "$library" | sed -n 's/.*Library soname: \[\(.*\)\].*/\1/p')
fi
[ -n "$exported" ] || { echo "no export found in $library"; exit 1; }
others=$(printf '%s\n' "$exported" | grep -v '^sik_' || true)
if [ -n "$others" ]; then
    echo "exported symbols without the sik_ prefix:"; printf '%s\n' "$others"; exit 1
fi
declared=$(grep -o '\bsik_[a-z0-9_]*(' "$header" | tr -d '(' | sort -u)
[ -n "$declared" ] || { echo "no sik_ function found in $header"; exit 1; }
for name in $declared; do
    printf '%s\n' "$exported" | grep -qx "$name" || { echo "missing export: $name"; exit 1; }
done
extra=$(printf '%s\n' "$exported" | grep -vxF "$declared" || true)
if [ -n "$extra" ]; then
    echo "exported but not declared in the header:"; printf '%s\n' "$extra"; exit 1
fi
[ "$actual" = "$soname" ] || { echo "library name is '$actual', expected '$soname'"; exit 1; }
echo "symbols: $(printf '%s\n' "$exported" | wc -l) exports, all sik_ and all declared; loads as $actual"
