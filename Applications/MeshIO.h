// Reading and writing surface meshes by file extension for the `polysmooth` command.
#ifndef polysmooth_cli_MeshIO_h
#define polysmooth_cli_MeshIO_h

#include "vtkSmartPointer.h"

#include <string>

class vtkPolyData;

namespace polysmooth_cli
{

class OutputFile;

enum class MeshFormat
{
  Unknown,
  PLY,
  STL,
  OBJ,
  VTP,
  LegacyVTK
};

/// The format named by the extension of @p path, case-insensitive.
MeshFormat FormatOfPath(const std::string& path);

/// ".ply, .stl, .obj, .vtp or .vtk", for messages.
const char* KnownExtensions();

/**
 * Reads the surface mesh in @p path. Returns nullptr with a one-line @p error when the
 * extension is unknown, the file is missing, unreadable, empty or malformed, or it holds no
 * surface: no points, no polygons (only lines or vertices), or volume cells. A legacy file
 * with another dataset type made of polygons only (an unstructured grid of triangles, say)
 * is converted to polydata keeping its points in order.
 */
vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path, std::string& error);

/**
 * True when XML files with appended data can be read in this process: PolySmoothExpatFix is in
 * front of expat (see Utilities/ExpatReparseFix), or expat does not defer reparsing.
 */
bool ReadsAppendedXML();

/**
 * One line on the above for `--version` and for read errors.
 */
std::string XMLReadingNote();

/**
 * The bytes of @p mesh in @p format (binary unless @p ascii; OBJ is text always), made in
 * memory: VTK's PLY, VTP and legacy writers to a string (they do not report failed writes to
 * files, and the VTP writer crashes on a full disk), STL and OBJ by polysmooth itself.
 */
bool SerializeSurface(
  vtkPolyData* mesh, MeshFormat format, bool ascii, std::string& bytes, std::string& error);

/**
 * Writes @p mesh to @p path in the format of its extension through @p file (opened on @p path
 * already, or opened here): the bytes are made in memory, written with every write checked,
 * synced and renamed onto @p path only when complete. On failure nothing is left behind and
 * an existing @p path is unchanged. Returns false with a one-line @p error.
 */
bool WriteSurface(
  vtkPolyData* mesh, OutputFile& file, const std::string& path, bool ascii, std::string& error);
bool WriteSurface(vtkPolyData* mesh, const std::string& path, bool ascii, std::string& error);

}

#endif
