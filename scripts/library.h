/* Loading the FMU's library as an importer does, on Linux (dlopen) and Windows (LoadLibrary),
 * so the C drivers scripts/leakcheck.c and leakcheck3.c build for both (scripts/windows_test.sh
 * cross-compiles them with MinGW-w64 and runs them under Wine). Include before <stdio.h>.
 *   open_library(path) -> 1, or 0 with the reason on stderr; sym(name) -> the export, or exit 2. */
#ifdef _WIN32
#define __USE_MINGW_ANSI_STDIO 1 /* C99 printf (%zu, %.17g round trip) instead of msvcrt's */
#include <windows.h>
#else
#include <dlfcn.h>
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
static HMODULE lib;
static int open_library(const char *path) {
    lib = LoadLibraryA(path);
    if (!lib) fprintf(stderr, "LoadLibrary %s failed: error %lu\n", path, GetLastError());
    return lib != NULL;
}
static void *lookup(const char *n) {
    FARPROC f = GetProcAddress(lib, n);
    void *p = NULL;
    if (f) memcpy(&p, &f, sizeof p);
    return p;
}
static void close_library(void) { FreeLibrary(lib); }
#else
static void *lib;
static int open_library(const char *path) {
    lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) fprintf(stderr, "%s\n", dlerror());
    return lib != NULL;
}
static void *lookup(const char *n) { return dlsym(lib, n); }
static void close_library(void) { dlclose(lib); }
#endif

static void *sym(const char *n) {
    void *p = lookup(n);
    if (!p) { fprintf(stderr, "missing %s\n", n); exit(2); }
    return p;
}
