// CanRender() of Report.h, apart because Xlib's macros clash with VTK's headers.
#include "Report.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"

#include <cstdlib>
#include <cstring>

#ifdef POLYSMOOTH_HAS_X11
#include <X11/Xlib.h>
#endif

namespace polysmooth_cli
{

bool CanRender(std::string& error)
{
  vtkNew<vtkRenderWindow> window;
  if (std::strcmp(window->GetClassName(), "vtkXOpenGLRenderWindow") != 0)
  {
    return true; // EGL, OSMesa or another platform: no X server needed
  }
  // VTK's X render window aborts the process when it cannot reach the X server.
  const char* display = std::getenv("DISPLAY");
#ifdef POLYSMOOTH_HAS_X11
  // The probe connection stays open until the process ends. An X server resets itself when its
  // last client disconnects, and a client connecting during that reset is dropped: closing the
  // probe here would let the render window's own connection, made a moment later, fail on an Xvfb
  // started without -noreset (xvfb-run's default), and VTK aborts on that.
  static Display* probe = nullptr;
  if (!probe)
  {
    probe = XOpenDisplay(nullptr);
  }
  if (probe)
  {
    return true;
  }
#else
  if (display && *display)
  {
    return true;
  }
#endif
  error = std::string("the report needs an X display to render off-screen (DISPLAY=") +
    (display ? display : "") + " cannot be opened): run under `xvfb-run -a`, or pass --no-report";
  return false;
}

}
