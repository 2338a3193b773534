// polysmooth's own readers (PLY, STL, OBJ) and the checks around VTK's (legacy VTK, VTP): every
// count is checked against the file's size before anything is allocated, every point id against
// the number of points, every face has at least 3 points and every coordinate is finite. See
// README.md here for why these readers are polysmooth's own.
#ifndef polysmooth_cli_MeshReaders_h
#define polysmooth_cli_MeshReaders_h

#include "vtkSmartPointer.h"

#include <string>

class vtkDataSet;
class vtkPolyData;

namespace polysmooth_cli
{

///@{
/**
 * Reads the whole file at @p path. Returns nullptr with @p error (the problem only, without the
 * file name: "truncated: ...") when the file is not a valid mesh of that format.
 */
vtkSmartPointer<vtkPolyData> ReadPLYFile(const std::string& path, std::string& error);
vtkSmartPointer<vtkPolyData> ReadSTLFile(const std::string& path, std::string& error);
vtkSmartPointer<vtkPolyData> ReadOBJFile(const std::string& path, std::string& error);
///@}

///@{
/**
 * Before VTK's reader: the counts the file declares (legacy VTK: POINTS, POLYGONS, CELLS,
 * CELL_TYPES, array sizes, each ASCII value a finite number; VTP: a Piece's NumberOfPoints,
 * NumberOfPolys, ..., every binary array's header, compressed or not, and the cell offsets)
 * against the file's size, so that a small file cannot make the reader allocate gigabytes.
 * False with @p error.
 */
bool PrecheckLegacyVTK(const std::string& path, std::string& error);
bool PrecheckVTP(const std::string& path, std::string& error);
///@}

/**
 * After a reader: finite points, every cell's point ids in range, at least 3 points per
 * polygon and strip (2 per line, 1 per vertex cell), in an unstructured grid every cell's
 * number of points one its type takes (VTK's sizes, linear and higher-order) and no type
 * without such a rule, a structured grid's points and a rectilinear grid's coordinates as
 * many as its dimensions, every point and cell data array as long as the points and cells.
 */
bool ValidateDataSet(vtkDataSet* data, std::string& error);

}

#endif
