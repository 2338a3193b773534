#include "vtkPolySmoothSetGet.h"

#include "vtkObject.h"

void vtkPolySmoothWarnNaN(vtkObject* self, const char* name, double kept)
{
  vtkWarningWithObjectMacro(
    self, << "Set" << name << "(NaN) refused: " << name << " keeps its value " << kept << ".");
}
