#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# cmake/isolate_target.sh — makes one relocatable object of a target's copy of the per-target
# sources in which nothing but the target's own namespace can be linked to from outside:
#
#   isolate_target.sh OUT TARGET LD NM OBJCOPY OBJDUMP READELF OBJECT...
#
# 1. `ld -r --force-group-allocation` links the objects into one, resolving their COMDAT groups
#    (inline functions, template instances) among themselves and dropping the groups.
# 2. Every symbol the object defines gets the suffix .TARGET (`nm -C` shows "[clone .avx512]"),
#    except those of namespace lanecast::TARGET (the dispatch tables). The object's own
#    references follow the renaming; references to symbols it does not define stay as they are
#    and bind to the baseline's definitions.
# Why: an inline function or template instance (ours, the standard library's, xsimd's, TBB's)
# compiled for x86-64-v4 is a weak definition with the same name as the baseline's copy, and
# the linker keeps one of the two for the whole program: were it the v4 one, baseline code would
# run AVX-512 instructions on a CPU without them. Renamed, the two copies can never meet.
# The script refuses an object that runs code at start-up (a static initialiser of a per-target
# source would run on every CPU) other than sanitizer module constructors, and one that defines
# mutable objects (see below).
set -euo pipefail
out=$1 target=$2 ld=$3 nm=$4 objcopy=$5 objdump=$6 readelf=$7
shift 7
partial="$out.partial.o"
symbols="$out.symbols"
"$ld" -r --force-group-allocation -o "$partial" "$@"
initialisers=$("$readelf" -W -r "$partial" |
    awk '/^Relocation section .*\.(init_array|ctors)/ { on = 1; next } /^Relocation section/ { on = 0 }
         on && NF >= 5 && $1 ~ /^[0-9a-f]+$/ { print $5 }' |
    grep -Ev '^(\.text\.)?(asan|sancov|ubsan|msan|tsan)\.module_ctor' || true)
if [ -n "$initialisers" ]; then
    echo "isolate_target.sh: the $target copy of the per-target sources has static initialisers:" >&2
    echo "$initialisers" >&2
    exit 1
fi
# Renaming gives the target its own copy of every object it defines too: harmless for constants
# (typeinfo, tables), wrong for mutable state, which must live in baseline sources. (Exempt: the
# personality pointer, and what sanitizer instrumentation adds to every object.)
mutable=$("$objdump" -t "$partial" | awk '$3 != "d" && $4 ~ /^\.(data|bss|tdata|tbss)($|\.)/ && $4 !~ /^\.data\.rel\.ro/ { print $NF }' |
    grep -Ev '^(DW\.ref\.|__sancov_gen_|__unnamed_[0-9]+$|_{2,3}asan_gen_)' || true)
if [ -n "$mutable" ]; then
    echo "isolate_target.sh: the $target copy of the per-target sources defines mutable objects:" >&2
    echo "$mutable" >&2
    exit 1
fi
keep="^_ZN[KVRO]*8lanecast${#target}${target}"
"$nm" --defined-only -P "$partial" |
    awk -v keep="$keep" -v suffix=".$target" '$2 !~ /^[aN]$/ && $1 !~ keep { print $1, $1 suffix }' |
    sort -u >"$symbols"
"$objcopy" --redefine-syms="$symbols" "$partial" "$out.tmp"
mv "$out.tmp" "$out"
rm -f "$partial"
