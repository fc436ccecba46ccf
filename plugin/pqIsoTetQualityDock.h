// "IsoTet Quality" dock: for the active Isotropic Tet Mesher, the histogram of the
// tetrahedra's minimum dihedral angles (5-degree bins) and the run statistics.
#ifndef pqIsoTetQualityDock_h
#define pqIsoTetQualityDock_h

#include <QDockWidget>
#include <QPointer>
#include <QVector>

class QLabel;
class QTableWidget;
class pqIsoTetHistogramWidget;
class pqPipelineSource;

class pqIsoTetQualityDock : public QDockWidget
{
  Q_OBJECT

public:
  pqIsoTetQualityDock(const QString& title, QWidget* parent = nullptr,
    Qt::WindowFlags flags = Qt::WindowFlags());
  pqIsoTetQualityDock(QWidget* parent = nullptr, Qt::WindowFlags flags = Qt::WindowFlags());
  ~pqIsoTetQualityDock() override = default;

protected:
  void showEvent(QShowEvent* event) override;

private Q_SLOTS:
  void setSource(pqPipelineSource* source);
  void refresh();

private:
  void constructor();
  void showMessage(const QString& message);
  /// Counts per 5-degree bin of MinDihedralAngle, computed on the server by ParaView's
  /// Histogram filter and moved to the client; empty on failure.
  QVector<int> fetchHistogram(pqPipelineSource* mesher) const;

  QPointer<pqPipelineSource> Source;
  QLabel* Summary = nullptr;
  pqIsoTetHistogramWidget* Histogram = nullptr;
  QTableWidget* Statistics = nullptr;
  bool Refreshing = false;
};

#endif
