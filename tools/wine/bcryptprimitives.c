/* A stand-in for bcryptprimitives.dll, which wine 8.0 lacks and Rust's std (1.78 and later)
 * imports for ProcessPrng: without it no Rust DLL or program loads under wine (error 126).
 * tools/cross.sh builds it into its test-only wine prefix; the FMUs never carry it (Windows 10
 * and later have the real DLL). ProcessPrng fills the buffer from advapi32's RtlGenRandom
 * (SystemFunction036), in chunks that fit its ULONG length. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) {
            return FALSE;
        }
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
