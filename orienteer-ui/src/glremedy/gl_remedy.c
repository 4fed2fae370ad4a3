/*
 * GLEW/GLX remedy for off-screen VTK through OSMesa (docs/architecture.md "Rendering").
 *
 * Debian's VTK 9.1 initialises OpenGL through a GLX build of GLEW. GLEW fetches every entry
 * point with glXGetProcAddressARB, which glvnd answers with dispatch stubs that do nothing for
 * an OSMesa context, and its GLX-only step (glxewInit) fails with GLEW_ERROR_GLX_VERSION_11_ONLY
 * (3) or GLEW_ERROR_NO_GLX_DISPLAY (4), which VTK treats as fatal.
 *
 * This library interposes both: while an OSMesa context is current, glXGetProcAddress[ARB]
 * answers with OSMesaGetProcAddress and glewInit maps codes 3 and 4 to GLEW_OK. Otherwise every
 * call passes through untouched to the next definition (RTLD_NEXT), so a GLX program linked
 * with it behaves exactly as before.
 *
 * Interposition only works if this library precedes libGLX/libGLEW in the global lookup order:
 * see orienteer_put_osmesa_first() in orienteer-ui/CMakeLists.txt.
 */
#define _GNU_SOURCE
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <stddef.h>

typedef void (*GlProc)(void);
typedef GlProc (*GetProcFn)(const unsigned char*);
typedef unsigned int (*GlewInitFn)(void);

enum { kGlewOk = 0, kGlewErrorGlx11Only = 3, kGlewErrorNoGlxDisplay = 4 };

static GlProc forward_get_proc(const char* symbol, const unsigned char* name) {
    GetProcFn next = (GetProcFn)dlsym(RTLD_NEXT, symbol);
    return next ? next(name) : NULL;
}

static GlProc osmesa_proc(const unsigned char* name) {
    return (GlProc)OSMesaGetProcAddress((const char*)name);
}

__attribute__((visibility("default"))) GlProc glXGetProcAddressARB(const unsigned char* name) {
    if (OSMesaGetCurrentContext() != NULL) return osmesa_proc(name);
    return forward_get_proc("glXGetProcAddressARB", name);
}

__attribute__((visibility("default"))) GlProc glXGetProcAddress(const unsigned char* name) {
    if (OSMesaGetCurrentContext() != NULL) return osmesa_proc(name);
    return forward_get_proc("glXGetProcAddress", name);
}

__attribute__((visibility("default"))) unsigned int glewInit(void) {
    GlewInitFn next = (GlewInitFn)dlsym(RTLD_NEXT, "glewInit");
    if (next == NULL) return kGlewErrorNoGlxDisplay;
    unsigned int result = next();
    if (OSMesaGetCurrentContext() != NULL &&
        (result == kGlewErrorGlx11Only || result == kGlewErrorNoGlxDisplay))
        return kGlewOk;
    return result;
}

/* Lets tests and the application confirm at run time that the remedy is the definition in use. */
__attribute__((visibility("default"))) int orienteer_glremedy_present(void) { return 1; }
