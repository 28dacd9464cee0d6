#include "framework/output/vtu_writer.hpp"

#include <cstring>
#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "framework/body.hpp"
#include "framework/errors.hpp"
#include "framework/output/atomic_file.hpp"

namespace tlsph {

namespace {

vtkSmartPointer<vtkDataArray> toVtk(const std::string& name, const FieldStore::Storage& storage) {
  vtkSmartPointer<vtkDataArray> out;
  std::visit(
      [&](const auto& v) {
        using T = typename std::decay_t<decltype(v)>::value_type;
        const auto n = static_cast<vtkIdType>(v.size());
        if constexpr (std::is_same_v<T, Index>) {
          auto a = vtkSmartPointer<vtkIntArray>::New();
          a->SetNumberOfValues(n);
          for (vtkIdType i = 0; i < n; ++i) a->SetValue(i, v[i]);
          out = a;
        } else {
          auto a = vtkSmartPointer<vtkDoubleArray>::New();
          if constexpr (std::is_same_v<T, Real>) {
            a->SetNumberOfValues(n);
            for (vtkIdType i = 0; i < n; ++i) a->SetValue(i, v[i]);
          } else if constexpr (std::is_same_v<T, Vec3>) {
            a->SetNumberOfComponents(3);
            a->SetNumberOfTuples(n);
            for (vtkIdType i = 0; i < n; ++i)
              for (int c = 0; c < 3; ++c) a->SetTypedComponent(i, c, v[i](c));
          } else {
            a->SetNumberOfComponents(9);
            a->SetNumberOfTuples(n);
            for (vtkIdType i = 0; i < n; ++i)
              for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) a->SetTypedComponent(i, 3 * r + c, v[i](r, c));
          }
          out = a;
        }
      },
      storage);
  out->SetName(name.c_str());
  return out;
}

}  // namespace

void writeVtu(const std::string& path, const FieldStore& fields, Real time) {
  const auto& x = fields.require<Vec3>(field::kPosition, "VTU output of '" + path + "'");
  const auto n = static_cast<vtkIdType>(x.size());

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) points->SetPoint(i, x[i](0), x[i](1), x[i](2));

  // One VTK_VERTEX cell per particle (ParaView's filters, e.g. Point Gaussian, expect cells).
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i <= n; ++i) offsets->SetValue(i, i);
  for (vtkIdType i = 0; i < n; ++i) connectivity->SetValue(i, i);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);

  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->SetCells(VTK_VERTEX, cells);

  vtkNew<vtkStringArray> units;
  units->SetName("units");
  for (const auto& name : fields.names()) {
    const FieldInfo& info = fields.info(name);
    if (!info.output) continue;
    grid->GetPointData()->AddArray(toVtk(name, fields.storage(name)));
    units->InsertNextValue(name + ": " + info.unit);
  }
  vtkNew<vtkDoubleArray> timeArray;
  timeArray->SetName("TIME");
  timeArray->InsertNextValue(time);
  grid->GetFieldData()->AddArray(timeArray);
  grid->GetFieldData()->AddArray(units);

  writeAtomically(path, [&](const std::string& tmp) {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    // A failed write is reported below with the file and the reason; VTK's own report is a
    // screen of executive dumps on stderr before it.
    writer->GlobalWarningDisplayOff();
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(grid);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();  // raw binary: smaller and faster than base64
    writer->SetCompressorTypeToLZ4();
    if (writer->Write() != 1 || writer->GetErrorCode() != 0) {
      // VTK passes the failed system call's errno on as its error code (28: ENOSPC).
      const unsigned long code = writer->GetErrorCode();
      const std::string reason = code > 0 && code < vtkErrorCode::UserError
                                     ? std::strerror(static_cast<int>(code))
                                     : vtkErrorCode::GetStringFromErrorCode(code);
      throw OutputError("cannot write VTU frame '" + path + "': " + reason +
                        freeSpaceNote(path));
    }
  });
}

}  // namespace tlsph
