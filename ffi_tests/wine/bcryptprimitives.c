/* SPDX-License-Identifier: MIT OR Apache-2.0
 * Test-only stand-in for Windows' bcryptprimitives.dll under Wine 8, which
 * lacks it: Rust's standard library imports ProcessPrng from it (Windows 10
 * and later have it). Forwards to RtlGenRandom (advapi32's SystemFunction036).
 * Built next to the cross-built tests only; never shipped. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        const ULONG chunk = length > 0x7fffffffu ? 0x7fffffffu : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
