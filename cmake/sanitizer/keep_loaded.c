/* Linked into the polysmooth command of a POLYSMOOTH_SANITIZE build only (see
 * cmake/PolySmoothSanitize.cmake): opens the libraries of POLYSMOOTH_SANITIZER_KEEP_LOADED
 * (Mesa's software OpenGL driver) once at start-up, never to be unloaded, so that LeakSanitizer
 * still sees the globals of the driver when the last render window has closed it. */
#include <dlfcn.h>

static const char* const polysmooth_keep_loaded[] = { POLYSMOOTH_SANITIZER_KEEP_LOADED_LIST, 0 };

__attribute__((constructor)) static void polysmooth_sanitizer_keep_loaded(void)
{
  for (const char* const* library = polysmooth_keep_loaded; *library; ++library)
  {
    dlopen(*library, RTLD_NOW | RTLD_GLOBAL | RTLD_NODELETE); /* absent: nothing to keep */
  }
}
