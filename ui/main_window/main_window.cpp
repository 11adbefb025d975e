#include "ui/report/report_writer.hpp"
#include "ui/main_window/main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QLabel>
#include <QLayout>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <atomic>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QScreen>
#include <QToolButton>
#include <QActionGroup>
#include <QTreeWidget>
#include "core/mission/mission_names.hpp"
#include "ui/document/replace_mission_command.hpp"
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTime>
#include <QToolBar>
#include <QUndoStack>
#include <algorithm>
#include <exception>
#include <utility>

#include "core/mission/mission_json.hpp"
#include "ui/dialogs/dialog_prompts.hpp"
#include "ui/document/autosaver.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/document/recent_files.hpp"
#include "ui/document/geojson_routes.hpp"
#include "ui/imv/imv_maps_view.hpp"
#include "ui/imv/imv_view.hpp"
#include "ui/main_window/dock_action.hpp"
#include "ui/map/map_model.hpp"
#include "ui/plots/plots_panel.hpp"
#include "ui/map/map_route_editor.hpp"
#include "ui/map/map_widget.hpp"
#include "ui/panels/mission_form_panel.hpp"
#include "ui/panels/mission_summary_panel.hpp"
#include "ui/panels/route_panel.hpp"
#include "ui/panels/route_table.hpp"
#include "ui/map/map_layers_menu.hpp"
#include "ui/targets/targets_feature.hpp"
#include "ui/telemetry/telemetry_feature.hpp"
#include "ui/view3d/view3d_feature.hpp"
#include "ui/timeline/time_source.hpp"
#include "ui/timeline/timeline_widget.hpp"
#include "ui/worker/compute_controller.hpp"

namespace vizir::ui {

namespace {

const char* const kGeometryKey = "mainWindow/geometry";
const char* const kStateKey = "mainWindow/state";
// Bump when docks or tool bars change so an old saved state is not applied to a new layout.
constexpr int kLayoutVersion = 6;

/// The platform's bindings of `standard` followed by those of `extra` it lacks.
QList<QKeySequence> withKeys(QKeySequence::StandardKey standard, std::initializer_list<QKeyCombination> extra) {
  QList<QKeySequence> keys = QKeySequence::keyBindings(standard);
  for (QKeyCombination k : extra)
    if (!keys.contains(QKeySequence(k))) keys << QKeySequence(k);
  return keys;
}

QStringList toQStringList(const std::vector<std::string>& v) {
  QStringList out;
  for (const auto& s : v) out << QString::fromStdString(s);
  return out;
}

}  // namespace

MainWindow::MainWindow(MainWindowOptions options, QWidget* parent)
    : QMainWindow(parent),
      options_(std::move(options)),
      prompts_(std::make_unique<DialogPrompts>()),
      doc_(new MissionDocument(this)),
      recent_(std::make_unique<RecentFiles>()),
      summary_(new MissionSummaryPanel(doc_, this)) {
  setObjectName(QStringLiteral("mainWindow"));
  if (options_.autosave) {
    autosaver_ = new Autosaver(doc_, options_.recoveryDir, this);
    connect(autosaver_, &Autosaver::autosaved, this,
            [this](const QString& p) { log(tr("Autosaved to %1").arg(p)); });
    connect(autosaver_, &Autosaver::autosaveFailed, this,
            [this](const QString& m) { log(tr("Autosave failed: %1").arg(m)); });
  }
  summary_->setObjectName(QStringLiteral("missionSummary"));
  time_ = new TimeSource(this);
  compute_ = new ComputeController(doc_, this);
  mapModel_ = new MapModel(this);
  editor_ = new MapRouteEditor(doc_, mapModel_, this);
  map_ = new MapWidget(mapModel_, editor_, this);
  setCentralWidget(map_);
  createActions();
  createMenus();
  createRouteTools();
  createDocks();
  createStatusBar();
  createComputation();
  telemetry_ = new TelemetryFeature(this, fileMenu_, importAct_, viewMenu_);
  view3d_ = new View3DFeature(this, viewMenu_);
  targets_ = new TargetsFeature(this, fileMenu_, importAct_, viewMenu_);

  connect(doc_, &MissionDocument::pathChanged, this, [this] { updateTitle(); updateFileLabel(); });
  connect(doc_, &MissionDocument::modifiedChanged, this, [this] { updateTitle(); });
  updateTitle();
  updateFileLabel();
  // The window's minimum from the final docks (one computed while they were being added and
  // tabbed is larger, and would stop a smaller window, e.g. an 800x600 screenshot).
  layout()->invalidate();
  layout()->activate();
  resize(1280, 800);
  // The first window fills the screen: its available geometry (a window manager's panels
  // excluded), maximized where there is a window manager to do it.
  if (options_.persistLayout && !(layoutRestored_ = restoreLayout())) {
    if (QScreen* sc = screen()) setGeometry(sc->availableGeometry());
    setWindowState(windowState() | Qt::WindowMaximized);
  }
  // Docks moved by the user keep their place and size.
  for (QDockWidget* d : findChildren<QDockWidget*>())
    connect(d, &QDockWidget::dockLocationChanged, this, [this] { userArranged_ = true; });
}

bool MainWindow::event(QEvent* e) {
  // A press on the window itself is on a dock separator: the user sizes the docks now.
  if (e->type() == QEvent::MouseButtonPress) userArranged_ = true;
  return QMainWindow::event(e);
}

void MainWindow::resizeEvent(QResizeEvent* e) {
  QMainWindow::resizeEvent(e);
  if (!layoutRestored_ && !userArranged_) applyDefaultDockSizes();
}

void MainWindow::applyDefaultDockSizes() {
  // The planning column about a third of the width, the messages a ninth of the height, the
  // results a third of it: at 1280x800 the map keeps 840x350 px, at 1920x1080 1295x575.
  auto* planning = findChild<QDockWidget*>(QStringLiteral("missionDock"));
  auto* results = findChild<QDockWidget*>(QStringLiteral("plotsDock"));
  if (!planning || !results) return;
  const int w = width(), h = height();
  resizeDocks({planning}, {std::clamp(w * 34 / 100, 360, 620)}, Qt::Horizontal);
  resizeDocks({planning, messagesDock_}, {h, std::clamp(h / 9, 70, 140)}, Qt::Vertical);
  resizeDocks({results}, {std::clamp(h * 35 / 100, 200, 480)}, Qt::Vertical);
}

MainWindow::~MainWindow() = default;

void MainWindow::setPrompts(std::unique_ptr<UserPrompts> prompts) { prompts_ = std::move(prompts); }

void MainWindow::createActions() {
  QStyle* st = style();
  newAct_ = new QAction(st->standardIcon(QStyle::SP_FileIcon), tr("&New"), this);
  newAct_->setShortcut(QKeySequence::New);
  newAct_->setStatusTip(tr("Start a new mission from the defaults"));
  connect(newAct_, &QAction::triggered, this, &MainWindow::newMission);

  openAct_ = new QAction(st->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"), this);
  openAct_->setShortcut(QKeySequence::Open);
  openAct_->setStatusTip(tr("Open a mission file"));
  connect(openAct_, &QAction::triggered, this, &MainWindow::open);

  saveAct_ = new QAction(st->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save"), this);
  saveAct_->setShortcut(QKeySequence::Save);
  saveAct_->setStatusTip(tr("Save the mission"));
  connect(saveAct_, &QAction::triggered, this, &MainWindow::save);

  saveAsAct_ = new QAction(tr("Save &As…"), this);
  saveAsAct_->setShortcuts(withKeys(QKeySequence::SaveAs, {Qt::CTRL | Qt::SHIFT | Qt::Key_S}));
  saveAsAct_->setStatusTip(tr("Save the mission under a new name"));
  connect(saveAsAct_, &QAction::triggered, this, &MainWindow::saveAs);

  quitAct_ = new QAction(tr("&Quit"), this);
  quitAct_->setShortcut(QKeySequence::Quit);
  quitAct_->setMenuRole(QAction::QuitRole);
  connect(quitAct_, &QAction::triggered, this, &QWidget::close);

  undoAct_ = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
  undoAct_->setShortcut(QKeySequence::Undo);
  redoAct_ = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
  // The platform's keys (X11's scheme has only Ctrl+Shift+Z) and Ctrl+Y, which users expect too.
  redoAct_->setShortcuts(withKeys(QKeySequence::Redo, {Qt::CTRL | Qt::Key_Y, Qt::CTRL | Qt::SHIFT | Qt::Key_Z}));

  aboutAct_ = new QAction(tr("&About Vizir"), this);
  aboutAct_->setMenuRole(QAction::AboutRole);
  connect(aboutAct_, &QAction::triggered, this, &MainWindow::about);
}

void MainWindow::createMenus() {
  QMenu* file = fileMenu_ = menuBar()->addMenu(tr("&File"));
  file->addAction(newAct_);
  file->addAction(openAct_);
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  recentMenu_->setObjectName(QStringLiteral("recentMenu"));
  connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
  rebuildRecentMenu();
  file->addSeparator();
  file->addAction(saveAct_);
  file->addAction(saveAsAct_);
  file->addSeparator();
  importAct_ = file->addAction(tr("&Import Routes (GeoJSON)…"), this, &MainWindow::importGeoJson);
  exportAct_ = file->addAction(tr("&Export Routes (GeoJSON)…"), this, &MainWindow::exportGeoJson);
  file->addAction(tr("Export &Report (HTML, PDF)…"), this, &MainWindow::exportReport);
  file->addSeparator();
  file->addAction(quitAct_);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(undoAct_);
  edit->addAction(redoAct_);

  viewMenu_ = menuBar()->addMenu(tr("&View"));

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(aboutAct_);
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);

  fileToolBar_ = addToolBar(tr("File"));
  fileToolBar_->setObjectName(QStringLiteral("fileToolBar"));
  fileToolBar_->setMovable(false);
  fileToolBar_->addAction(newAct_);
  fileToolBar_->addAction(openAct_);
  fileToolBar_->addAction(saveAct_);
}

void MainWindow::createDocks() {
  auto* summaryDock = new QDockWidget(tr("Mission"), this);
  summaryDock->setObjectName(QStringLiteral("missionDock"));
  summaryDock->setWidget(summary_);
  addDockWidget(Qt::RightDockWidgetArea, summaryDock);

  routePanel_ = new RoutePanel(doc_, this);
  auto* routeDock = new QDockWidget(tr("Route"), this);
  routeDock->setObjectName(QStringLiteral("routeDock"));
  routeDock->setWidget(routePanel_);
  addDockWidget(Qt::RightDockWidgetArea, routeDock);
  connect(mapModel_, &MapModel::selectionChanged, routePanel_,
          [this](int route, int) { routePanel_->setRoute(route); });
  connect(summary_->routeTable(), &QTreeWidget::currentItemChanged, this,
          [this](QTreeWidgetItem* it) {
            if (it) mapModel_->select(summary_->routeTable()->indexOfTopLevelItem(it));
          });

  forms_ = new MissionFormPanel(doc_, this);
  auto* formsDock = new QDockWidget(tr("Edit parameters"), this);
  formsDock->setObjectName(QStringLiteral("parametersDock"));
  formsDock->setWidget(forms_);
  addDockWidget(Qt::RightDockWidgetArea, formsDock);

  plots_ = new PlotsPanel(this);
  auto* plotsDock = new QDockWidget(tr("Plots"), this);
  plotsDock->setObjectName(QStringLiteral("plotsDock"));
  plotsDock->setWidget(plots_);
  addDockWidget(Qt::BottomDockWidgetArea, plotsDock);
  imv_ = new ImvView(this);
  auto* imvDock = new QDockWidget(tr("Image motion"), this);
  imvDock->setObjectName(QStringLiteral("imvDock"));
  imvDock->setWidget(imv_);
  addDockWidget(Qt::BottomDockWidgetArea, imvDock);
  auto* imvMaps = new ImvMapsView(this);
  auto* imvMapsDock = new QDockWidget(tr("IMV maps"), this);
  imvMapsDock->setObjectName(QStringLiteral("imvMapsDock"));
  imvMapsDock->setWidget(imvMaps);
  addDockWidget(Qt::BottomDockWidgetArea, imvMapsDock);
  connect(compute_, &ComputeController::resultChanged, imvMaps, &ImvMapsView::setResult);
  connect(time_, &TimeSource::timeChanged, imvMaps, &ImvMapsView::setTime);
  connect(mapModel_, &MapModel::selectionChanged, plots_,
          [this](int route, int) { plots_->setSelectedRoute(route); });

  // The timeline is a tool bar along the bottom: the whole width for the slider.
  timeline_ = new TimelineWidget(time_, this);
  auto* timeBar = new QToolBar(tr("Timeline"), this);
  timeBar->setObjectName(QStringLiteral("timelineToolBar"));
  timeBar->addWidget(timeline_);
  addToolBar(Qt::BottomToolBarArea, timeBar);

  messagesDock_ = new QDockWidget(tr("Messages"), this);
  messagesDock_->setObjectName(QStringLiteral("messagesDock"));
  messages_ = new QPlainTextEdit(messagesDock_);
  messages_->setReadOnly(true);
  messages_->setMaximumBlockCount(2000);
  messages_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  messages_->setPlaceholderText(tr("Files opened and saved, errors and autosaves appear here."));
  messagesDock_->setWidget(messages_);
  addDockWidget(Qt::RightDockWidgetArea, messagesDock_);
  splitDockWidget(summaryDock, messagesDock_, Qt::Vertical);
  // Two tab groups, so every tab's title reads in full at 1280x800: planning (the mission, the
  // selected route, the parameters) in a column on the right, over the messages; results (plots,
  // image motion, IMV maps, then the 3D view and telemetry) under the map, as wide as it. The
  // docks can be rearranged (the layout is saved); sizes follow the window (applyDefaultDockSizes).
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
  tabifyDockWidget(summaryDock, routeDock);
  tabifyDockWidget(routeDock, formsDock);
  tabifyDockWidget(plotsDock, imvDock);
  tabifyDockWidget(imvDock, imvMapsDock);
  summaryDock->raise();
  plotsDock->raise();

  viewMenu_->addAction(showDockAction(messagesDock_, QKeySequence(Qt::ALT | Qt::Key_0)));
  viewMenu_->addAction(showDockAction(summaryDock));
  viewMenu_->addAction(showDockAction(routeDock));
  viewMenu_->addAction(showDockAction(formsDock));
  viewMenu_->addAction(timeBar->toggleViewAction());
  viewMenu_->addAction(showDockAction(plotsDock));
  viewMenu_->addAction(showDockAction(imvDock));
  viewMenu_->addAction(showDockAction(imvMapsDock));
  viewMenu_->addSeparator();
  addMapLayersMenu(viewMenu_, map_);
  viewMenu_->addAction(fileToolBar_->toggleViewAction());
  viewMenu_->addAction(routeToolBar_->toggleViewAction());
}

void MainWindow::createStatusBar() {
  fileLabel_ = new QLabel(this);
  fileLabel_->setObjectName(QStringLiteral("fileLabel"));
  fileLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  cursorLabel_ = new QLabel(tr("lat —  lon —"), this);
  cursorLabel_->setObjectName(QStringLiteral("cursorLabel"));
  cursorLabel_->setToolTip(tr("Geodetic latitude and longitude under the cursor"));
  timeLabel_ = new QLabel(this);
  timeLabel_->setObjectName(QStringLiteral("timeLabel"));
  timeLabel_->setToolTip(tr("Mission time, seconds from the epoch"));
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("computeProgress"));
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(220);
  progress_->setTextVisible(true);
  progress_->hide();
  cancelButton_ = new QToolButton(this);
  cancelButton_->setObjectName(QStringLiteral("cancelComputeButton"));
  cancelButton_->setIcon(style()->standardIcon(QStyle::SP_BrowserStop));
  cancelButton_->setToolTip(tr("Cancel the computation"));
  cancelButton_->hide();
  // While a drawing tool is active, what a click does and the keys, in place of the file name.
  hintLabel_ = new QLabel(this);
  hintLabel_->setObjectName(QStringLiteral("drawHint"));
  hintLabel_->hide();
  connect(editor_, &MapRouteEditor::hintChanged, this, [this] {
    const QString hint = editor_->hint();
    hintLabel_->setText(hint);
    hintLabel_->setVisible(!hint.isEmpty());
    fileLabel_->setVisible(hint.isEmpty());
  });
  statusBar()->addWidget(fileLabel_, 1);
  statusBar()->addWidget(hintLabel_, 1);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancelButton_);
  statusBar()->addPermanentWidget(cursorLabel_);
  statusBar()->addPermanentWidget(timeLabel_);
  setMissionTime(std::nullopt);
}

void MainWindow::setMissionTime(std::optional<double> t_s) {
  if (t_s) {
    time_->setSpan(std::min(time_->start_s(), *t_s), std::max(time_->end_s(), *t_s));
    time_->setTime(*t_s);
    t_s = time_->time_s();
  }
  missionTime_ = t_s;
  timeLabel_->setText(t_s ? tr("t = %1 s").arg(*t_s, 0, 'f', 3) : tr("t = — s"));
}

void MainWindow::updateTitle() {
  setWindowTitle(tr("%1[*] — Vizir").arg(doc_->displayName()));
  setWindowModified(doc_->isModified());
}

void MainWindow::updateFileLabel() {
  fileLabel_->setText(doc_->path().isEmpty() ? tr("New mission (not saved)")
                                             : QDir::toNativeSeparators(doc_->path()));
}

void MainWindow::log(const QString& line) {
  messages_->appendPlainText(QTime::currentTime().toString(QStringLiteral("HH:mm:ss  ")) + line);
}

bool MainWindow::maybeSave() {
  if (!doc_->isModified()) return true;
  switch (prompts_->askSaveChanges(this, doc_->displayName())) {
    case UserPrompts::SaveChoice::Save: return save();
    case UserPrompts::SaveChoice::Discard:
      if (autosaver_) autosaver_->removeRecovery();
      return true;
    case UserPrompts::SaveChoice::Cancel: return false;
  }
  return false;
}

void MainWindow::newMission() {
  if (!maybeSave()) return;
  doc_->newMission();
  map_->fitToRoutes();
  log(tr("New mission"));
}

void MainWindow::open() {
  if (!maybeSave()) return;
  QString dir = doc_->path().isEmpty() ? QString() : QFileInfo(doc_->path()).absolutePath();
  if (dir.isEmpty() && !recent_->files().isEmpty()) dir = QFileInfo(recent_->files().first()).absolutePath();
  const QString path = QFileDialog::getOpenFileName(this, tr("Open Mission"), dir,
                                                    tr("Vizir missions (*.json);;All files (*)"));
  if (!path.isEmpty()) openFile(path);
}

bool MainWindow::openFile(const QString& path) {
  try {
    doc_->open(path);
  } catch (const ScenarioError& e) {
    const QStringList lines = toQStringList(e.messages());
    for (const auto& l : lines) log(l);
    prompts_->reportErrors(this, tr("Cannot open “%1”: the mission is not valid.")
                                     .arg(QFileInfo(path).fileName()), lines);
    return false;
  } catch (const std::exception& e) {
    log(QString::fromStdString(e.what()));
    prompts_->reportErrors(this, tr("Cannot open “%1”.").arg(QFileInfo(path).fileName()),
                           {QString::fromStdString(e.what())});
    return false;
  }
  map_->fitToRoutes();
  recent_->add(doc_->path());
  rebuildRecentMenu();
  log(tr("Opened %1").arg(doc_->path()));
  offerRecovery();
  return true;
}

bool MainWindow::offerRecovery() {
  if (!autosaver_) return false;
  const auto rec = Autosaver::findNewerRecovery(autosaver_->recoveryDir(), doc_->path());
  if (!rec) return false;
  if (!prompts_->offerRecovery(this, doc_->displayName(), *rec, QFileInfo(*rec).lastModified()))
    return false;
  try {
    doc_->adoptRecovered(loadMission(rec->toStdString()), doc_->path());
  } catch (const ScenarioError& e) {
    prompts_->reportErrors(this, tr("The autosaved copy cannot be read."), toQStringList(e.messages()));
    return false;
  } catch (const std::exception& e) {
    prompts_->reportErrors(this, tr("The autosaved copy cannot be read."), {QString::fromStdString(e.what())});
    return false;
  }
  map_->fitToRoutes();
  log(tr("Recovered the autosaved copy %1").arg(*rec));
  return true;
}

bool MainWindow::save() {
  if (doc_->path().isEmpty()) return saveAs();
  return saveTo(doc_->path());
}

bool MainWindow::saveAs() {
  QString start = doc_->path().isEmpty() ? QDir::home().filePath(QStringLiteral("mission.json")) : doc_->path();
  QString path = QFileDialog::getSaveFileName(this, tr("Save Mission As"), start,
                                              tr("Vizir missions (*.json)"));
  if (path.isEmpty()) return false;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
  return saveTo(path);
}

bool MainWindow::saveTo(const QString& path) {
  try {
    doc_->saveAs(path);
  } catch (const ScenarioError& e) {
    prompts_->reportErrors(this, tr("Cannot save “%1”.").arg(QFileInfo(path).fileName()),
                           toQStringList(e.messages()));
    return false;
  } catch (const std::exception& e) {
    prompts_->reportErrors(this, tr("Cannot save “%1”.").arg(QFileInfo(path).fileName()),
                           {QString::fromStdString(e.what())});
    return false;
  }
  if (autosaver_) autosaver_->removeRecovery();
  recent_->add(doc_->path());
  rebuildRecentMenu();
  log(tr("Saved %1").arg(doc_->path()));
  return true;
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList files = recent_->files();
  for (int i = 0; i < files.size(); ++i) {
    const QString& f = files[i];
    QString text = QStringLiteral("&%1  %2").arg(i + 1).arg(QFileInfo(f).fileName());
    QAction* a = recentMenu_->addAction(text);
    a->setData(f);
    a->setToolTip(f);
    a->setStatusTip(f);
    connect(a, &QAction::triggered, this, [this, f] { openRecent(f); });
  }
  if (!files.isEmpty()) {
    recentMenu_->addSeparator();
    recentMenu_->addAction(tr("&Clear Menu"), this, [this] {
      recent_->clear();
      rebuildRecentMenu();
    });
  }
  recentMenu_->setEnabled(!files.isEmpty());
}

void MainWindow::openRecent(const QString& path) {
  if (!QFileInfo::exists(path)) {
    recent_->remove(path);
    rebuildRecentMenu();
    prompts_->inform(this, tr("“%1” no longer exists.").arg(QFileInfo(path).fileName()),
                     tr("%1\nwas moved or deleted; it has been removed from the recent files.").arg(path));
    return;
  }
  if (!maybeSave()) return;
  openFile(path);
}

void MainWindow::about() {
  QMessageBox::about(
      this, tr("About Vizir"),
      tr("<h3>Vizir %1</h3><p>Attitude guidance for scanning Earth-observation satellites: "
         "routes, guidance laws, image motion, closed-loop attitude control.</p>"
         "<p>Mission files: <code>vizir-scenario/1</code> JSON. Batch use: "
         "<code>vizir-cli --help</code>.</p>")
          .arg(QCoreApplication::applicationVersion()));
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  if (autosaver_) autosaver_->removeRecovery();
  if (options_.persistLayout) saveLayout();
  event->accept();
}

bool MainWindow::restoreLayout() {
  // The geometry only with a state of this layout version: an older layout's window size goes.
  QSettings s;
  const QByteArray state = s.value(kStateKey).toByteArray();
  if (state.isEmpty() || !restoreState(state, kLayoutVersion)) return false;
  const QByteArray geo = s.value(kGeometryKey).toByteArray();
  if (!geo.isEmpty()) restoreGeometry(geo);
  return true;
}

void MainWindow::saveLayout() {
  QSettings s;
  s.setValue(kGeometryKey, saveGeometry());
  s.setValue(kStateKey, saveState(kLayoutVersion));
}


void MainWindow::createRouteTools() {
  QMenu* menu = new QMenu(tr("&Routes"), this);
  menuBar()->insertMenu(viewMenu_->menuAction(), menu);
  routeToolBar_ = addToolBar(tr("Routes"));
  routeToolBar_->setObjectName(QStringLiteral("routeToolBar"));
  auto* group = new QActionGroup(this);
  group->setExclusive(true);
  // Single-letter shortcuts act only while the map has the focus (as Delete does), so they never
  // fire while a text field, table or list elsewhere takes the keys; picking a tool gives the map
  // the focus, so Enter, Esc and Backspace go to the drawing at once.
  auto addTool = [&](const QString& text, const QString& tip, std::optional<RouteKind> kind,
                     const QKeySequence& key) {
    QAction* a = group->addAction(text);
    a->setObjectName(QStringLiteral("tool") + text);
    a->setCheckable(true);
    a->setStatusTip(tip);
    a->setToolTip(QStringLiteral("<b>%1</b> (%2)<br>%3").arg(text, key.toString(QKeySequence::NativeText), tip));
    a->setShortcut(key);
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    a->setData(kind ? static_cast<int>(*kind) : -1);
    connect(a, &QAction::triggered, this, [this, kind] {
      editor_->setDrawKind(kind);
      map_->setFocus(Qt::ShortcutFocusReason);
    });
    menu->addAction(a);
    routeToolBar_->addAction(a);
    map_->addAction(a);
    drawActs_ << a;
  };
  addTool(tr("Select"), tr("Click a route's point to select it, drag it to move it, Delete removes "
                           "it; drag empty ground to pan, the wheel zooms"),
          std::nullopt, QKeySequence(Qt::Key_S));
  addTool(tr("Track"), tr("Click the map: a 60 s track route at the timeline's time (the "
                          "satellite's own pass, no points)"),
          RouteKind::Track, QKeySequence(Qt::Key_T));
  addTool(tr("Orthodromic"), tr("Draw a great-circle route: click its points; Enter or a "
                                "double-click finishes, Esc cancels"),
          RouteKind::Orthodromic, QKeySequence(Qt::Key_O));
  addTool(tr("Curve"), tr("Draw a curved route (a spline through the points you click); Enter or "
                          "a double-click finishes, Esc cancels"),
          RouteKind::Curve, QKeySequence(Qt::Key_C));
  addTool(tr("Area"), tr("Draw an area to image in strips: click its corners; Enter or a "
                         "double-click finishes, Esc cancels"),
          RouteKind::Area, QKeySequence(Qt::Key_A));
  addTool(tr("Stereo"), tr("Click a target: a stereo pair, two looks at it, before and after "
                           "the closest approach"),
          RouteKind::Stereo, QKeySequence(Qt::Key_P));
  drawActs_.first()->setChecked(true);
  connect(editor_, &MapRouteEditor::drawKindChanged, this, [this](std::optional<RouteKind> k) {
    if (QAction* a = drawAction(k ? std::optional<int>(static_cast<int>(*k)) : std::nullopt))
      a->setChecked(true);
  });
  menu->addSeparator();
  QAction* del = menu->addAction(tr("Delete Selection"), editor_, &MapRouteEditor::deleteSelection);
  del->setShortcut(QKeySequence::Delete);
  del->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  map_->addAction(del);
}

QAction* MainWindow::drawAction(std::optional<int> kind) const {
  for (QAction* a : drawActs_)
    if (a->data().toInt() == kind.value_or(-1)) return a;
  return nullptr;
}

void MainWindow::createComputation() {
  QMenu* menu = new QMenu(tr("&Compute"), this);
  menuBar()->insertMenu(viewMenu_->menuAction(), menu);
  computeAct_ = menu->addAction(tr("&Compute Now"), compute_, &ComputeController::compute);
  computeAct_->setShortcut(QKeySequence(Qt::Key_F5));
  cancelAct_ = menu->addAction(tr("C&ancel Computation"), compute_, &ComputeController::cancel);
  cancelAct_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
  cancelAct_->setEnabled(false);
  autoComputeAct_ = menu->addAction(tr("&Recompute After Each Edit"));
  autoComputeAct_->setCheckable(true);
  autoComputeAct_->setChecked(true);
  connect(autoComputeAct_, &QAction::toggled, compute_, &ComputeController::setAutoCompute);
  connect(cancelButton_, &QToolButton::clicked, compute_, &ComputeController::cancel);

  connect(compute_, &ComputeController::busyChanged, this, [this](bool busy) {
    progress_->setVisible(busy);
    cancelButton_->setVisible(busy);
    cancelAct_->setEnabled(busy);
    if (busy) progress_->setValue(0);
  });
  connect(compute_, &ComputeController::progressed, this, [this](double f, const QString& stage) {
    progress_->setValue(static_cast<int>(f * 1000));
    progress_->setFormat(stage);
  });
  connect(compute_, &ComputeController::message, this, &MainWindow::log);
  connect(compute_, &ComputeController::resultChanged, this, [this](const ComputeResultPtr& r) {
    mapModel_->setResult(r);
    routePanel_->setResult(r);
    summary_->setResult(r);
    plots_->setResult(r);
    imv_->setResult(r);
    time_->setSpan(r->span_t0_s, r->span_t1_s);
    if (!missionTime_ && !r->mission.routes.empty()) {  // the earliest route: routes may be in any order
      double first = r->mission.routes.front().start_s;
      for (const RouteSpec& s : r->mission.routes) first = std::min(first, s.start_s);
      time_->setTime(first);
    }
    log(tr("Computed %1 routes, %2 problems").arg(r->routes.size()).arg(r->errors.size()));
  });
  connect(time_, &TimeSource::timeChanged, this, [this](double t) {
    missionTime_ = t;
    timeLabel_->setText(tr("t = %1 s").arg(t, 0, 'f', 3));
    mapModel_->setTime(t);
    plots_->setTime(t);
    imv_->setTime(t);
    editor_->setNewRouteStart(t);
  });
  connect(doc_, &MissionDocument::missionChanged, this, [this] {
    mapModel_->setMission(doc_->mission());
    timeline_->setRoutes(doc_->mission().routes);
  });
  connect(map_, &MapWidget::cursorMoved, this, [this](double lat, double lon) {
    cursorLabel_->setText(tr("lat %1°  lon %2°").arg(lat, 0, 'f', 4).arg(lon, 0, 'f', 4));
  });
  connect(map_, &MapWidget::cursorLeft, this, [this] { cursorLabel_->setText(tr("lat —  lon —")); });
  if (!mapModel_->dayImageProblem().isEmpty()) log(mapModel_->dayImageProblem());
  mapModel_->setMission(doc_->mission());
}

void MainWindow::computeNow() { compute_->computeNow(); }

void MainWindow::importGeoJson() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Import Routes"), QString(),
                                                    tr("GeoJSON (*.geojson *.json);;All files (*)"));
  if (!path.isEmpty()) importGeoJsonFile(path);
}

void MainWindow::exportGeoJson() {
  QString path = QFileDialog::getSaveFileName(this, tr("Export Routes"), QString(),
                                              tr("GeoJSON (*.geojson)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".geojson");
  exportGeoJsonFile(path);
}

void MainWindow::exportReport() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Export Report into a folder"));
  if (!dir.isEmpty()) exportReportTo(dir);
}

bool MainWindow::exportReportTo(const QString& dir) {
  // The report draws with widgets, so it is made here; the progress dialog keeps the window
  // painted between its steps and its Cancel stops it (nothing is written then).
  QProgressDialog dialog(tr("Writing the report…"), tr("Cancel"), 0, 100, this);
  dialog.setWindowModality(Qt::WindowModal);
  dialog.setMinimumDuration(300);
  std::atomic<bool> cancel{false};
  Progress progress;
  progress.cancel = &cancel;
  progress.report = [&](double fraction, const std::string& stage) {
    dialog.setValue(static_cast<int>(100 * fraction));
    dialog.setLabelText(tr("Writing the report: %1").arg(QString::fromStdString(stage)));
    QApplication::processEvents();
    if (dialog.wasCanceled()) cancel = true;
  };
  const QString mission = doc_->path().isEmpty() ? tr("unsaved mission") : doc_->path();
  try {
    writeReport(compute_->result(), mission.toStdString(), dir.toStdString(), ReportOptions{}, progress);
    log(tr("Wrote the report %1/report.html and report.pdf").arg(dir));
    return true;
  } catch (const Cancelled&) {
    log(tr("Report cancelled: nothing written"));
  } catch (const std::exception& e) {
    log(QString::fromStdString(e.what()));
    prompts_->reportErrors(this, tr("Cannot write the report."), {QString::fromStdString(e.what())});
  }
  return false;
}

bool MainWindow::importGeoJsonFile(const QString& path) {
  try {
    const std::vector<RouteSpec> routes = loadGeoJsonRoutes(path);
    Mission m = doc_->mission();
    m.routes.insert(m.routes.end(), routes.begin(), routes.end());
    doc_->undoStack()->push(new ReplaceMissionCommand(
        doc_, m, tr("Import %1 routes from %2").arg(routes.size()).arg(QFileInfo(path).fileName())));
    log(tr("Imported %1 routes from %2").arg(routes.size()).arg(path));
    return true;
  } catch (const std::exception& e) {
    log(QString::fromStdString(e.what()));
    prompts_->reportErrors(this, tr("Cannot import “%1”.").arg(QFileInfo(path).fileName()),
                           {QString::fromStdString(e.what())});
    return false;
  }
}

bool MainWindow::exportGeoJsonFile(const QString& path) {
  try {
    saveGeoJsonRoutes(doc_->mission(), path);
    log(tr("Exported the routes to %1").arg(path));
    return true;
  } catch (const std::exception& e) {
    prompts_->reportErrors(this, tr("Cannot export “%1”.").arg(QFileInfo(path).fileName()),
                           {QString::fromStdString(e.what())});
    return false;
  }
}

}  // namespace vizir::ui
