#include "pqIsoTetQualityDock.h"

#include "pqActiveObjects.h"
#include "pqPipelineSource.h"
#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkType.h"

#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cstdlib>
#include <iostream>

namespace
{
constexpr double BinDegrees = 5.0;
// The minimum dihedral angle of a tetrahedron is at most 70.53 degrees (the regular one).
constexpr int BinCount = 15;

/// ISOTET_QUALITY_DOCK_TRACE set: print what the dock shows, for tests.
bool traceRequested()
{
  return std::getenv("ISOTET_QUALITY_DOCK_TRACE") != nullptr;
}

bool isIsoTetMesher(pqPipelineSource* source)
{
  vtkSMProxy* proxy = source ? source->getProxy() : nullptr;
  return proxy && std::string(proxy->GetXMLGroup()) == "filters" &&
    std::string(proxy->GetXMLName()) == "IsoTetMesher";
}
}

/// Bar chart of the histogram, one bar per 5-degree bin; bars under 15 degrees in red.
class pqIsoTetHistogramWidget : public QWidget
{
public:
  explicit pqIsoTetHistogramWidget(QWidget* parent)
    : QWidget(parent)
  {
    this->setMinimumHeight(160);
  }

  void setCounts(const QVector<int>& counts)
  {
    this->Counts = counts;
    this->update();
  }

protected:
  void paintEvent(QPaintEvent*) override
  {
    QPainter painter(this);
    painter.fillRect(this->rect(), this->palette().base());
    if (this->Counts.isEmpty())
    {
      return;
    }
    const int labelHeight = painter.fontMetrics().height() + 4;
    // Side margins leave room for the first and last axis labels.
    const double margin = painter.fontMetrics().horizontalAdvance("75\u00B0") / 2.0 + 4;
    const QRectF plot(margin, labelHeight, this->width() - 2 * margin, this->height() - 2 * labelHeight);
    const int largest = std::max(1, *std::max_element(this->Counts.begin(), this->Counts.end()));
    const double barWidth = plot.width() / this->Counts.size();
    for (int bin = 0; bin < this->Counts.size(); ++bin)
    {
      const double height = plot.height() * this->Counts[bin] / largest;
      const QRectF bar(plot.left() + bin * barWidth + 1, plot.bottom() - height, barWidth - 2, height);
      painter.fillRect(bar, bin * BinDegrees < 15 ? QColor(200, 60, 50) : QColor(70, 120, 190));
      if (this->Counts[bin] > 0)
      {
        painter.setPen(this->palette().text().color());
        painter.drawText(QRectF(bar.left() - 10, bar.top() - labelHeight, bar.width() + 20, labelHeight),
          Qt::AlignHCenter | Qt::AlignBottom, QString::number(this->Counts[bin]));
      }
    }
    painter.setPen(this->palette().text().color());
    for (int bin = 0; bin <= this->Counts.size(); bin += 3)
    {
      const double x = plot.left() + bin * barWidth;
      painter.drawText(QRectF(x - 20, plot.bottom(), 40, labelHeight), Qt::AlignCenter,
        QString::number(bin * BinDegrees) + QChar(0x00B0));
    }
  }

private:
  QVector<int> Counts;
};

pqIsoTetQualityDock::pqIsoTetQualityDock(const QString& title, QWidget* parent, Qt::WindowFlags flags)
  : QDockWidget(title, parent, flags)
{
  this->constructor();
}

pqIsoTetQualityDock::pqIsoTetQualityDock(QWidget* parent, Qt::WindowFlags flags)
  : QDockWidget(parent, flags)
{
  this->constructor();
}

void pqIsoTetQualityDock::constructor()
{
  this->setWindowTitle("IsoTet Quality");
  auto* content = new QWidget(this);
  auto* layout = new QVBoxLayout(content);
  this->Summary = new QLabel(content);
  this->Summary->setWordWrap(true);
  this->Histogram = new pqIsoTetHistogramWidget(content);
  this->Statistics = new QTableWidget(0, 2, content);
  this->Statistics->setHorizontalHeaderLabels({ "Statistic", "Value" });
  this->Statistics->horizontalHeader()->setStretchLastSection(true);
  this->Statistics->verticalHeader()->setVisible(false);
  this->Statistics->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addWidget(this->Summary);
  layout->addWidget(new QLabel("Minimum dihedral angle per tetrahedron (5-degree bins):", content));
  layout->addWidget(this->Histogram, 1);
  layout->addWidget(new QLabel("Run statistics:", content));
  layout->addWidget(this->Statistics, 1);
  this->setWidget(content);

  QObject::connect(&pqActiveObjects::instance(), &pqActiveObjects::sourceChanged, this,
    &pqIsoTetQualityDock::setSource);
  this->setSource(pqActiveObjects::instance().activeSource());
}

void pqIsoTetQualityDock::setSource(pqPipelineSource* source)
{
  if (this->Source)
  {
    QObject::disconnect(this->Source, nullptr, this, nullptr);
  }
  this->Source = isIsoTetMesher(source) ? source : nullptr;
  if (this->Source)
  {
    // Re-read after every execution of the mesher (Apply, property changes from Python).
    QObject::connect(this->Source, QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated),
      this, &pqIsoTetQualityDock::refresh);
  }
  this->refresh();
}

void pqIsoTetQualityDock::showEvent(QShowEvent* event)
{
  QDockWidget::showEvent(event);
  this->refresh();
}

void pqIsoTetQualityDock::showMessage(const QString& message)
{
  this->Summary->setText(message);
  this->Histogram->setCounts({});
  this->Statistics->setRowCount(0);
}

void pqIsoTetQualityDock::refresh()
{
  // Hidden: nothing to show, and no extra server work, except under the test trace (the
  // GUI test cannot open the dock, which ParaView hides at first). The histogram's own
  // update can emit signals: no re-entry.
  if ((!this->isVisible() && !traceRequested()) || this->Refreshing)
  {
    return;
  }
  this->Refreshing = true;
  if (!this->Source)
  {
    this->showMessage("Select an Isotropic Tet Mesher in the Pipeline Browser.");
  }
  else
  {
    vtkPVDataInformation* info = this->Source->getSourceProxy()->GetDataInformation(0);
    if (!info || info->GetNumberOfCells() == 0)
    {
      this->showMessage(QString("%1: no tetrahedra (not applied yet, Generate Mesh off, or "
                                "meshing failed: see the Output Messages).")
                          .arg(this->Source->getSMName()));
    }
    else
    {
      const QVector<int> counts = this->fetchHistogram(this->Source);
      int under15 = 0;
      for (int bin = 0; bin < counts.size() && bin * BinDegrees < 15; ++bin)
      {
        under15 += counts[bin];
      }
      vtkPVArrayInformation* angles =
        info->GetCellDataInformation()->GetArrayInformation("MinDihedralAngle");
      const double smallest = angles ? angles->GetComponentRange(0)[0] : 0.0;
      this->Summary->setText(QString("%1: %2 tetrahedra, %3 vertices; smallest dihedral "
                                     "angle %4%5, %6 tetrahedra under 15%5.")
                               .arg(this->Source->getSMName())
                               .arg(info->GetNumberOfCells())
                               .arg(info->GetNumberOfPoints())
                               .arg(smallest, 0, 'f', 2)
                               .arg(QChar(0x00B0))
                               .arg(under15));
      this->Histogram->setCounts(counts);

      // The run statistics are one-value field data arrays: their range is the value.
      vtkPVDataSetAttributesInformation* fields = info->GetFieldDataInformation();
      const int arrays = fields ? fields->GetNumberOfArrays() : 0;
      this->Statistics->setRowCount(arrays);
      for (int i = 0; i < arrays; ++i)
      {
        vtkPVArrayInformation* array = fields->GetArrayInformation(i);
        const double value = array->GetComponentRange(0)[0];
        const bool integral = array->GetDataType() != VTK_FLOAT && array->GetDataType() != VTK_DOUBLE;
        this->Statistics->setItem(i, 0, new QTableWidgetItem(array->GetName()));
        this->Statistics->setItem(i, 1,
          new QTableWidgetItem(integral ? QString::number(static_cast<long long>(value))
                                        : QString::number(value, 'g', 4)));
      }
      this->Statistics->resizeColumnToContents(0);
      if (traceRequested())
      {
        int binned = 0;
        for (int count : counts)
        {
          binned += count;
        }
        if (binned == info->GetNumberOfCells())
        {
          std::cout << "IsoTet Quality dock: all " << binned << " tets binned, " << arrays
                    << " statistics" << std::endl;
        }
        else
        {
          std::cout << "IsoTet Quality dock: only " << binned << " of "
                    << info->GetNumberOfCells() << " tets binned" << std::endl;
        }
      }
    }
  }
  this->Refreshing = false;
}

QVector<int> pqIsoTetQualityDock::fetchHistogram(pqPipelineSource* mesher) const
{
  vtkSMSessionProxyManager* proxyManager = mesher->proxyManager();
  // Unregistered helper proxies: they never appear in the Pipeline Browser and die here.
  auto histogram = vtkSmartPointer<vtkSMSourceProxy>::Take(
    vtkSMSourceProxy::SafeDownCast(proxyManager->NewProxy("filters", "ExtractHistogram")));
  auto reduction = vtkSmartPointer<vtkSMSourceProxy>::Take(
    vtkSMSourceProxy::SafeDownCast(proxyManager->NewProxy("filters", "ReductionFilter")));
  auto mover = vtkSmartPointer<vtkSMSourceProxy>::Take(
    vtkSMSourceProxy::SafeDownCast(proxyManager->NewProxy("filters", "ClientServerMoveData")));
  if (!histogram || !reduction || !mover)
  {
    return {};
  }
  vtkSMPropertyHelper(histogram, "Input").Set(mesher->getProxy(), 0);
  vtkSMPropertyHelper(histogram, "SelectInputArray")
    .SetInputArrayToProcess(vtkDataObject::FIELD_ASSOCIATION_CELLS, "MinDihedralAngle");
  vtkSMPropertyHelper(histogram, "BinCount").Set(BinCount);
  vtkSMPropertyHelper(histogram, "UseCustomBinRanges").Set(1);
  const double range[2] = { 0.0, BinCount * BinDegrees };
  vtkSMPropertyHelper(histogram, "CustomBinRanges").Set(range, 2);
  histogram->UpdateVTKObjects();

  // Under MPI the histogram filter reduces to rank 0: bring that rank's table.
  vtkSMPropertyHelper(reduction, "Input").Set(histogram, 0);
  vtkSMPropertyHelper(reduction, "PassThrough").Set(0);
  reduction->UpdateVTKObjects();
  reduction->UpdatePipeline();

  vtkSMPropertyHelper(mover, "Input").Set(reduction, 0);
  vtkSMPropertyHelper(mover, "OutputDataType").Set(VTK_TABLE);
  mover->UpdateVTKObjects();
  mover->UpdatePipeline();

  auto* algorithm = vtkAlgorithm::SafeDownCast(mover->GetClientSideObject());
  vtkTable* table = algorithm ? vtkTable::SafeDownCast(algorithm->GetOutputDataObject(0)) : nullptr;
  vtkDataArray* values =
    table ? vtkArrayDownCast<vtkDataArray>(table->GetColumnByName("bin_values")) : nullptr;
  QVector<int> counts;
  for (vtkIdType bin = 0; values && bin < values->GetNumberOfTuples(); ++bin)
  {
    counts.push_back(static_cast<int>(values->GetTuple1(bin)));
  }
  return counts;
}
