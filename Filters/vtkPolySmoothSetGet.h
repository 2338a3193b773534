/**
 * @file   vtkPolySmoothSetGet.h
 * @brief  vtkPolySmoothSetClampMacro: vtkSetClampMacro that refuses NaN.
 *
 * vtkSetClampMacro lets NaN through (NaN < min and NaN > max are both false), and a NaN
 * parameter then poisons every computation. vtkPolySmoothSetClampMacro defines the same
 * methods (Set<name>, Get<name>MinValue, Get<name>MaxValue; the wrappers see them as usual),
 * but a NaN argument is refused: the value stays as it was and a warning names the setter.
 * Infinities are clamped as before.
 */
#ifndef vtkPolySmoothSetGet_h
#define vtkPolySmoothSetGet_h

#include "PolySmoothFiltersModule.h" // for export macro
#include "vtkSetGet.h"

class vtkObject;

/// Warns that @p self refused NaN in its setter Set<@p name>, keeping @p kept; used by the macro.
POLYSMOOTHFILTERS_EXPORT void vtkPolySmoothWarnNaN(vtkObject* self, const char* name, double kept);

#define vtkPolySmoothSetClampMacro(name, type, min, max)                                          \
  virtual void Set##name(type _arg)                                                                \
  {                                                                                                \
    if (_arg != _arg)                                                                              \
    {                                                                                              \
      vtkPolySmoothWarnNaN(this, #name, static_cast<double>(this->name));                          \
      return;                                                                                      \
    }                                                                                              \
    const type _clamped = (_arg < min ? min : (_arg > max ? max : _arg));                          \
    if (this->name != _clamped)                                                                    \
    {                                                                                              \
      this->name = _clamped;                                                                       \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  virtual type Get##name##MinValue() { return min; }                                               \
  virtual type Get##name##MaxValue() { return max; }

#endif
