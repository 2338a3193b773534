// The Convergence output of Polynomial Smoothing in a line chart: Iteration on the x axis, and
// the displacement and move columns as the curves (Iteration, Width and UnmovedVertices, whose
// values are tens of times larger, would flatten them). ParaView picks a chart's x array and
// visible series from fixed lists of names; this file sets them for the representations of the
// Convergence port when they are registered, after ParaView gave them its defaults (not while a
// state is loaded), so a user's later changes and a loaded state stay as they are.
//
// The plugin library is loaded into every ParaView process; where it is loaded with a proxy
// manager (the client, pvpython, pvbatch), a static object watches the active session's proxy
// manager.
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMProxyManager.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMStringVectorProperty.h"
#include "vtkWeakPointer.h"

#include <cstring>
#include <string>
#include <vector>

namespace
{
// The Convergence table's columns: shown as curves, or not.
const char* const Columns[][2] = { { "Iteration", "0" }, { "Width", "0" },
  { "MeanDisplacement", "1" }, { "MaxDisplacement", "1" }, { "MeanMove", "1" },
  { "MaxMove", "1" }, { "UnmovedVertices", "0" } };

bool Is(vtkSMProxy* proxy, const char* xmlName)
{
  return proxy && proxy->GetXMLName() && std::strcmp(proxy->GetXMLName(), xmlName) == 0;
}

void SetChartDefaults(vtkSMProxy* representation)
{
  if (!Is(representation, "XYChartRepresentation") || !representation->GetProperty("Input"))
  {
    return;
  }
  vtkSMPropertyHelper input(representation, "Input", true);
  if (input.GetNumberOfElements() < 1 || input.GetOutputPort(0) != 1 ||
    !Is(input.GetAsProxy(0), "PolynomialSmoothing"))
  {
    return;
  }
  if (representation->GetProperty("UseIndexForXAxis") && representation->GetProperty("XArrayName"))
  {
    vtkSMPropertyHelper(representation, "UseIndexForXAxis").Set(0);
    vtkSMPropertyHelper(representation, "XArrayName").Set("Iteration");
  }
  if (auto* series =
        vtkSMStringVectorProperty::SafeDownCast(representation->GetProperty("SeriesVisibility")))
  {
    std::vector<std::string> visibility;
    for (const auto& column : Columns)
    {
      visibility.emplace_back(column[0]);
      visibility.emplace_back(column[1]);
    }
    series->SetElements(visibility);
  }
  representation->UpdateVTKObjects();
}

class ChartDefaults
{
public:
  ChartDefaults()
  {
    if (!vtkSMProxyManager::IsInitialized())
    {
      return; // a server process: no proxies here
    }
    this->OnRegister->SetClientData(this);
    this->OnRegister->SetCallback([](vtkObject*, unsigned long, void*, void* data) {
      const auto* info = static_cast<vtkSMProxyManager::RegisteredProxyInformation*>(data);
      // A state being loaded has the chart as the user left it.
      if (info && info->Type == vtkSMProxyManager::RegisteredProxyInformation::PROXY &&
        info->Proxy && info->GroupName && std::strcmp(info->GroupName, "representations") == 0 &&
        !(info->Proxy->GetSessionProxyManager() &&
          info->Proxy->GetSessionProxyManager()->GetInLoadXMLState()))
      {
        SetChartDefaults(info->Proxy);
      }
    });
    this->OnSession->SetClientData(this);
    this->OnSession->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      static_cast<ChartDefaults*>(self)->Watch();
    });
    vtkSMProxyManager::GetProxyManager()->AddObserver(
      vtkSMProxyManager::ActiveSessionChanged, this->OnSession);
    this->Watch();
  }

  ~ChartDefaults()
  {
    for (const auto& watched : this->Watched)
    {
      if (watched)
      {
        watched->RemoveObserver(this->OnRegister);
      }
    }
    if (vtkSMProxyManager::IsInitialized())
    {
      vtkSMProxyManager::GetProxyManager()->RemoveObserver(this->OnSession);
    }
  }
  ChartDefaults(const ChartDefaults&) = delete;
  ChartDefaults& operator=(const ChartDefaults&) = delete;

private:
  // Observe the active session's proxy manager, once each.
  void Watch()
  {
    vtkSMSessionProxyManager* manager =
      vtkSMProxyManager::GetProxyManager()->GetActiveSessionProxyManager();
    if (!manager)
    {
      return;
    }
    for (const auto& watched : this->Watched)
    {
      if (watched == manager)
      {
        return;
      }
    }
    manager->AddObserver(vtkCommand::RegisterEvent, this->OnRegister);
    this->Watched.emplace_back(manager);
  }

  vtkNew<vtkCallbackCommand> OnRegister;
  vtkNew<vtkCallbackCommand> OnSession;
  std::vector<vtkWeakPointer<vtkSMSessionProxyManager>> Watched;
};

const ChartDefaults TheChartDefaults;
} // namespace
