#include "MeshIO.h"

#include "Console.h"

#include "vtkCellArray.h"
#include "vtkCellTypes.h"
#include "vtkDataSet.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkGeometryFilter.h"
#include "vtkOBJReader.h"
#include "vtkOBJWriter.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLReader.h"
#include "vtkSTLWriter.h"
#include "vtkWriter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#ifdef POLYSMOOTH_HAS_EXPAT_FIX
#include "polysmooth_expat_fix.h"
#endif

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

namespace polysmooth_cli
{
namespace
{

std::string Quote(const std::string& path)
{
  return "'" + path + "'";
}

const char* FormatName(MeshFormat format)
{
  switch (format)
  {
    case MeshFormat::PLY:
      return "PLY";
    case MeshFormat::STL:
      return "STL";
    case MeshFormat::OBJ:
      return "OBJ";
    case MeshFormat::VTP:
      return "VTK XML PolyData";
    case MeshFormat::LegacyVTK:
      return "legacy VTK";
    default:
      return "unknown";
  }
}

// Checks what the file system can tell before a reader is involved.
bool CheckReadableFile(const std::string& path, std::string& error)
{
  namespace fs = std::filesystem;
  std::error_code code;
  const fs::file_status status = fs::status(path, code);
  if (!fs::exists(status))
  {
    error = Quote(path) + " does not exist";
    return false;
  }
  if (fs::is_directory(status))
  {
    error = Quote(path) + " is a directory, not a mesh file";
    return false;
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream)
  {
    error = Quote(path) + " cannot be opened: " + std::strerror(errno);
    return false;
  }
  if (stream.peek() == std::ifstream::traits_type::eof())
  {
    error = Quote(path) + " is empty";
    return false;
  }
  return true;
}

// Runs a reader, turning the errors VTK reports into @p error.
bool RunReader(vtkAlgorithm* reader, const std::string& path, MeshFormat format, std::string& error)
{
  Console::Get().BeginCapture();
  reader->Update();
  const std::string messages = Console::Get().EndCapture();
  if (!messages.empty() || reader->GetErrorCode() != 0)
  {
    error = "cannot read " + Quote(path) + " as " + FormatName(format) + ": " +
      (messages.empty() ? "the reader failed" : messages);
    if (messages.find("Error parsing XML") != std::string::npos && !ReadsAppendedXML())
    {
      error += " (" + XMLReadingNote() + ")";
    }
    return false;
  }
  return true;
}

// A dataset that is not polydata is accepted when it is made of polygons only; volume cells
// or no polygons at all mean it is not a surface.
vtkSmartPointer<vtkPolyData> SurfaceOfDataSet(
  vtkDataSet* data, const std::string& path, std::string& error)
{
  std::map<int, vtkIdType> volumeCells;
  vtkIdType surfaceCells = 0;
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c)
  {
    const int type = data->GetCellType(c);
    const int dimension = vtkCellTypes::GetDimension(static_cast<unsigned char>(type));
    if (dimension == 3)
    {
      ++volumeCells[type];
    }
    else if (dimension == 2)
    {
      ++surfaceCells;
    }
  }
  if (!volumeCells.empty())
  {
    std::ostringstream cells;
    for (const auto& entry : volumeCells)
    {
      cells << (cells.tellp() > 0 ? ", " : "") << entry.second << ' '
            << vtkCellTypes::GetClassNameFromTypeId(entry.first);
    }
    error = Quote(path) + " is not a surface: it is a " + data->GetClassName() +
      " with volume cells (" + cells.str() +
      "); extract its boundary surface first (vtkGeometryFilter, ParaView's Extract Surface)";
    return nullptr;
  }
  if (surfaceCells == 0)
  {
    error = Quote(path) + " is not a surface: its " + data->GetClassName() + " has " +
      std::to_string(data->GetNumberOfCells()) + " cells and none of them is a polygon";
    return nullptr;
  }
  vtkNew<vtkGeometryFilter> surface;
  surface->MergingOff(); // keeps the input points, in order
  surface->SetInputData(data);
  surface->Update();
  return surface->GetOutput();
}

bool CheckSurface(vtkPolyData* mesh, const std::string& path, std::string& error)
{
  if (mesh->GetNumberOfPoints() == 0)
  {
    error = Quote(path) + " contains no points";
    return false;
  }
  if (mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0)
  {
    error = Quote(path) + " is not a surface: it has no polygons or triangle strips (" +
      std::to_string(mesh->GetNumberOfLines()) + " lines, " +
      std::to_string(mesh->GetNumberOfVerts()) + " vertex cells, " +
      std::to_string(mesh->GetNumberOfPoints()) + " points)";
    return false;
  }
  return true;
}

}

bool ReadsAppendedXML()
{
#ifdef POLYSMOOTH_HAS_EXPAT_FIX
  return polysmooth_expat_fix_active() != 0;
#else
  return true; // PolySmoothExpatFix is built wherever expat defers reparsing
#endif
}

std::string XMLReadingNote()
{
#ifdef POLYSMOOTH_HAS_EXPAT_FIX
  return ReadsAppendedXML()
    ? "XML appended data: readable (PolySmoothExpatFix turns expat's reparse deferral off)"
    : "XML appended data: NOT readable, PolySmoothExpatFix is not in front of expat; "
      "set LD_PRELOAD to its libPolySmoothExpatFix.so";
#else
  return "XML appended data: readable (expat does not defer reparsing)";
#endif
}

MeshFormat FormatOfPath(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::map<std::string, MeshFormat> formats = { { ".ply", MeshFormat::PLY },
    { ".stl", MeshFormat::STL }, { ".obj", MeshFormat::OBJ }, { ".vtp", MeshFormat::VTP },
    { ".vtk", MeshFormat::LegacyVTK } };
  const auto found = formats.find(extension);
  return found == formats.end() ? MeshFormat::Unknown : found->second;
}

const char* KnownExtensions()
{
  return ".ply, .stl, .obj, .vtp or .vtk";
}

vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path, std::string& error)
{
  const MeshFormat format = FormatOfPath(path);
  if (format == MeshFormat::Unknown)
  {
    error = Quote(path) + " has an unknown extension: polysmooth reads " +
      std::string(KnownExtensions()) + " files";
    return nullptr;
  }
  if (!CheckReadableFile(path, error))
  {
    return nullptr;
  }

  vtkSmartPointer<vtkPolyData> mesh;
  switch (format)
  {
    case MeshFormat::PLY:
    {
      vtkNew<vtkPLYReader> reader;
      if (!reader->CanReadFile(path.c_str()))
      {
        error = "cannot read " + Quote(path) + " as PLY: it does not start with a PLY header";
        return nullptr;
      }
      reader->SetFileName(path.c_str());
      if (!RunReader(reader, path, format, error))
      {
        return nullptr;
      }
      mesh = reader->GetOutput();
      break;
    }
    case MeshFormat::STL:
    {
      vtkNew<vtkSTLReader> reader; // merges the corners of the triangles into shared points
      reader->SetFileName(path.c_str());
      if (!RunReader(reader, path, format, error))
      {
        return nullptr;
      }
      mesh = reader->GetOutput();
      break;
    }
    case MeshFormat::OBJ:
    {
      vtkNew<vtkOBJReader> reader;
      reader->SetFileName(path.c_str());
      if (!RunReader(reader, path, format, error))
      {
        return nullptr;
      }
      mesh = reader->GetOutput();
      break;
    }
    case MeshFormat::VTP:
    {
      vtkNew<vtkXMLPolyDataReader> reader;
      reader->SetFileName(path.c_str());
      if (!RunReader(reader, path, format, error))
      {
        return nullptr;
      }
      mesh = reader->GetOutput();
      break;
    }
    case MeshFormat::LegacyVTK:
    {
      vtkNew<vtkGenericDataObjectReader> reader;
      reader->SetFileName(path.c_str());
      reader->ReadAllScalarsOn();
      reader->ReadAllVectorsOn();
      reader->ReadAllNormalsOn();
      reader->ReadAllTensorsOn();
      reader->ReadAllColorScalarsOn();
      reader->ReadAllTCoordsOn();
      reader->ReadAllFieldsOn();
      if (!RunReader(reader, path, format, error))
      {
        return nullptr;
      }
      vtkDataObject* data = reader->GetOutput();
      if (auto* polyData = vtkPolyData::SafeDownCast(data))
      {
        mesh = polyData;
      }
      else if (auto* dataSet = vtkDataSet::SafeDownCast(data))
      {
        mesh = SurfaceOfDataSet(dataSet, path, error);
        if (!mesh)
        {
          return nullptr;
        }
      }
      else
      {
        error = Quote(path) + " is not a surface: it holds " +
          (data ? std::string("a ") + data->GetClassName() : std::string("no dataset"));
        return nullptr;
      }
      break;
    }
    default:
      break;
  }
  if (!mesh || !CheckSurface(mesh, path, error))
  {
    return nullptr;
  }
  return mesh;
}

bool WriteSurface(vtkPolyData* mesh, const std::string& path, bool ascii, std::string& error)
{
  const MeshFormat format = FormatOfPath(path);
  // The temporary name keeps the extension: vtkPLYWriter appends ".ply" to names without it.
  const std::filesystem::path target(path);
  const std::string partial = (target.parent_path() /
    (target.stem().string() + ".polysmooth-part" + target.extension().string()))
                                .string();
  // vtkXMLWriter is no vtkWriter: keep the algorithm and how to make it write.
  vtkSmartPointer<vtkAlgorithm> writer;
  std::function<int()> write;
  switch (format)
  {
    case MeshFormat::PLY:
    {
      auto ply = vtkSmartPointer<vtkPLYWriter>::New();
      ply->SetFileType(ascii ? VTK_ASCII : VTK_BINARY);
      ply->SetFileName(partial.c_str());
      writer = ply;
      write = [ply]() { return ply->Write(); };
      break;
    }
    case MeshFormat::STL:
    {
      auto stl = vtkSmartPointer<vtkSTLWriter>::New();
      stl->SetFileType(ascii ? VTK_ASCII : VTK_BINARY);
      stl->SetFileName(partial.c_str());
      writer = stl;
      write = [stl]() { return stl->Write(); };
      break;
    }
    case MeshFormat::OBJ:
    {
      auto obj = vtkSmartPointer<vtkOBJWriter>::New();
      obj->SetFileName(partial.c_str());
      writer = obj;
      write = [obj]() { return obj->Write(); };
      break;
    }
    case MeshFormat::VTP:
    {
      auto vtp = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
      // Inline rather than appended data: other VTK 9.1/9.2 programs (Debian 12's ParaView
      // among them) cannot read appended data through an expat that defers reparsing (2.6,
      // and Debian 12's security update of 2.5) unless they preload PolySmoothExpatFix.
      if (ascii)
      {
        vtp->SetDataModeToAscii();
      }
      else
      {
        vtp->SetDataModeToBinary();
      }
      vtp->SetFileName(partial.c_str());
      writer = vtp;
      write = [vtp]() { return vtp->Write(); };
      break;
    }
    case MeshFormat::LegacyVTK:
    {
      auto legacy = vtkSmartPointer<vtkPolyDataWriter>::New();
      legacy->SetFileType(ascii ? VTK_ASCII : VTK_BINARY);
      legacy->SetFileVersion(vtkPolyDataWriter::VTK_LEGACY_READER_VERSION_4_2); // any VTK reads it
      legacy->SetFileName(partial.c_str());
      writer = legacy;
      write = [legacy]() { return legacy->Write(); };
      break;
    }
    default:
      error = Quote(path) + " has an unknown extension: polysmooth writes " +
        std::string(KnownExtensions()) + " files";
      return false;
  }
  writer->SetInputDataObject(mesh);
  Console::Get().BeginCapture();
  const int written = write();
  const std::string messages = Console::Get().EndCapture();
  std::error_code code;
  if (!written || writer->GetErrorCode() != 0 || !messages.empty())
  {
    std::filesystem::remove(partial, code);
    error = "cannot write " + Quote(path) + ": " +
      (messages.empty() ? std::string("the writer failed") : messages);
    return false;
  }
  std::filesystem::rename(partial, path, code);
  if (code)
  {
    error = "cannot write " + Quote(path) + ": " + code.message();
    std::filesystem::remove(partial, code);
    return false;
  }
  return true;
}

}
