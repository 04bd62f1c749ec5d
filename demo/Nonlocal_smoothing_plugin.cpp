// Copyright (c) 2026 CGAL Non-local Smoothing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Polyhedron demo plugin: Operations > Point Set Processing > Non-local position smoothing.
// Written in the style of the demo's Point_set_bilateral_smoothing_plugin.cpp.

#include "config.h"
#include "Scene_points_with_normal_item.h"
#include "Messages_interface.h"
#include <CGAL/Three/Polyhedron_demo_plugin_helper.h>
#include <CGAL/Three/Polyhedron_demo_plugin_interface.h>

#include <CGAL/nonlocal_position_smooth_point_set.h>
#include <CGAL/Point_set_3/IO.h>

#include <QAction>
#include <QApplication>
#include <QMainWindow>
#include <QMessageBox>
#include <QObject>
#include <QtPlugin>

#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

// run_with_qprogressdialog.h runs the functor in a worker thread, keeping the GUI (progress
// bar, Cancel button) alive, only if CGAL_HAS_STD_THREADS is defined; CGAL 5.x no longer
// defines it, so the demo's own plugins run in the GUI thread and cannot be cancelled.
#include <thread>
#ifndef CGAL_HAS_STD_THREADS
#  define CGAL_HAS_STD_THREADS
#endif
#include "run_with_qprogressdialog.h"

#include "ui_Nonlocal_smoothing_plugin.h"

namespace NLS = CGAL::Nonlocal_smoothing;
namespace NLP = CGAL::Nonlocal_smoothing::parameters;

struct Nonlocal_smoothing_settings
{
  NLS::Variant variant = NLS::default_variant;
  int number_of_neighbors = 0; // 0: the library's default (from the data with the improved variant)
  int number_of_iterations = int(NLS::default_number_of_iterations(NLS::default_variant));
  // The paper's variant only (the library rejects them with the improved one):
  double similarity_threshold = NLS::default_similarity_threshold;
  int maximum_similar_patches = 0; // 0: no cap
  NLS::Iteration_scheme scheme = NLS::Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES;

  bool paper() const { return variant == NLS::Variant::PAPER; }
};

// Runs in a worker thread (run_with_qprogressdialog): it must not throw, nor
// touch any Qt object.
struct Nonlocal_smoothing_functor
  : public Functor_with_signal_callback
{
  Point_set* points;
  Nonlocal_smoothing_settings settings;
  // shared_ptr because run_with_qprogressdialog copies the functor into the thread.
  boost::shared_ptr<NLS::Statistics> statistics;
  boost::shared_ptr<std::string> error;

  Nonlocal_smoothing_functor(Point_set* points, const Nonlocal_smoothing_settings& settings)
    : points(points), settings(settings),
      statistics(new NLS::Statistics()), error(new std::string()) { }

  void operator()()
  {
    try
    {
      const auto common = NLP::combine(CGAL::parameters::point_map(points->point_map())
                                         .number_of_iterations(settings.number_of_iterations)
                                         .callback(*(this->callback())),
                                       NLP::variant(settings.variant));
      // Each variant gets only its own parameters: the library rejects the others'.
      auto run = [&](const auto& np)
      {
        if(settings.paper())
          *statistics = CGAL::nonlocal_position_smooth_point_set<Concurrency_tag>(
            points->all_or_selection_if_not_empty(),
            NLP::combine(np,
                         NLP::similarity_threshold(settings.similarity_threshold),
                         NLP::iteration_scheme(settings.scheme),
                         NLP::maximum_similar_patches(std::size_t(settings.maximum_similar_patches))));
        else
          *statistics = CGAL::nonlocal_position_smooth_point_set<Concurrency_tag>(
            points->all_or_selection_if_not_empty(), np);
      };
      // K not given: the library chooses it (from the measured noise and spacing with the
      // improved variant, from the number of points with the paper's).
      if(settings.number_of_neighbors > 0)
        run(NLP::combine(common, NLP::number_of_neighbors(unsigned(settings.number_of_neighbors))));
      else
        run(common);
    }
    catch(const std::exception& e)
    {
      *error = e.what();
      if(error->empty())
        *error = "unknown error";
    }
    catch(...)
    {
      *error = "unknown error";
    }
    // run_with_qprogressdialog waits for a progress of exactly 1: make sure it
    // comes, also after an error or a last report below 1.
    *(this->callback()->latest_adv) = 1.;
  }
};

class Point_set_demo_nonlocal_smoothing_dialog
  : public QDialog, private Ui::NonlocalSmoothingDialog
{
  Q_OBJECT
public:
  // The defaults are the library's: K is not given unless the user sets it (the spin box's
  // minimum stands for "not given"), so that the improved variant takes it from the data.
  explicit Point_set_demo_nonlocal_smoothing_dialog(QWidget* parent = nullptr)
    : QDialog(parent)
  {
    setupUi(this);
    m_neighbors->setSpecialValueText(tr("from the data"));
    m_neighbors->setValue(m_neighbors->minimum());
    m_theta->setValue(NLS::default_similarity_threshold);
    // The threshold, the scheme and the cap belong to the paper's variant only; each variant has
    // its own default number of iterations (the library's).
    auto follow_variant = [this](int index)
    {
      const bool paper = index == 1;
      for(QWidget* w : std::initializer_list<QWidget*>{ m_theta, label_theta, m_scheme, label_scheme, m_cap, label_cap })
        w->setEnabled(paper);
      m_iterations->setValue(int(NLS::default_number_of_iterations(paper ? NLS::Variant::PAPER
                                                                         : NLS::Variant::IMPROVED)));
    };
    connect(m_variant, QOverload<int>::of(&QComboBox::currentIndexChanged), this, follow_variant);
    follow_variant(m_variant->currentIndex());
  }

  Nonlocal_smoothing_settings settings() const
  {
    Nonlocal_smoothing_settings s;
    s.number_of_neighbors = m_neighbors->value() == m_neighbors->minimum() ? 0 : m_neighbors->value();
    s.similarity_threshold = m_theta->value();
    s.number_of_iterations = m_iterations->value();
    s.variant = m_variant->currentIndex() == 1 ? NLS::Variant::PAPER : NLS::Variant::IMPROVED;
    s.maximum_similar_patches = m_cap->value();
    s.scheme = (m_scheme->currentIndex() == 1) ? NLS::Iteration_scheme::REUSE_FIRST_SEARCH
                                               : NLS::Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES;
    return s;
  }
  bool keep_copy() const { return m_keep_copy->isChecked(); }
};

using namespace CGAL::Three;

class Polyhedron_demo_nonlocal_smoothing_plugin
  : public QObject,
    public Polyhedron_demo_plugin_helper
{
  Q_OBJECT
  Q_INTERFACES(CGAL::Three::Polyhedron_demo_plugin_interface)
  Q_PLUGIN_METADATA(IID "com.geometryfactory.PolyhedronDemo.PluginInterface/1.0")

  QAction* actionNonlocalSmoothing = nullptr;
  Messages_interface* messages = nullptr;

public:
  void init(QMainWindow* mainWindow, CGAL::Three::Scene_interface* scene_interface,
            Messages_interface* m) override
  {
    scene = scene_interface;
    mw = mainWindow;
    messages = m;
    actionNonlocalSmoothing = new QAction(tr("Non-local position smoothing"), mainWindow);
    actionNonlocalSmoothing->setProperty("subMenuName", "Point Set Processing");
    actionNonlocalSmoothing->setObjectName("actionNonlocalSmoothing");
    autoConnectActions();
  }

  bool applicable(QAction*) const override
  {
    return qobject_cast<Scene_points_with_normal_item*>(scene->item(scene->mainSelectionIndex()));
  }

  QList<QAction*> actions() const override
  {
    return QList<QAction*>() << actionNonlocalSmoothing;
  }

public Q_SLOTS:
  void on_actionNonlocalSmoothing_triggered();

  // For the demo's Qt Script interface (the plugin is the script object
  // `nonlocal_smoothing_plugin`): smooths the selected point set item with the
  // given parameters, without any dialog; scheme is 1 or 2, number_of_neighbors 0
  // takes the library's default. Returns false, with a message on stderr, on
  // failure or interruption.
  bool smooth_selected_item(int number_of_neighbors, double similarity_threshold,
                            int number_of_iterations, int scheme);

  // For scripts too: the demo has no scriptable "save"; writes the selected
  // point set item as XYZ (with normals if it has some), as File > Save As does.
  bool save_selected_item_as_xyz(QString filename);

private:
  Scene_points_with_normal_item* selected_point_set_item() const
  {
    return qobject_cast<Scene_points_with_normal_item*>(scene->item(scene->mainSelectionIndex()));
  }

  bool smooth(Scene_points_with_normal_item* item,
              const Nonlocal_smoothing_settings& settings,
              bool keep_copy, bool interactive);
};

bool Polyhedron_demo_nonlocal_smoothing_plugin::smooth(Scene_points_with_normal_item* item,
                                                       const Nonlocal_smoothing_settings& settings,
                                                       bool keep_copy, bool interactive)
{
  Point_set* points = item->point_set();
  if(points == nullptr)
    return false;
  const CGAL::Three::Scene_interface::Item_id index = scene->item_id(item);

  std::cerr << "Non-local position smoothing of " << item->name().toStdString()
            << " (" << std::distance(points->all_or_selection_if_not_empty().begin(),
                                     points->all_or_selection_if_not_empty().end())
            << " points) with K = "
            << (settings.number_of_neighbors > 0 ? std::to_string(settings.number_of_neighbors) : "the library's default")
            << ", "
            << settings.number_of_iterations << " iteration(s), ";
  // The threshold, the scheme and the cap belong to the paper's variant only.
  if(settings.paper())
    std::cerr << "the paper's variant, theta = " << settings.similarity_threshold << ", scheme "
              << int(settings.scheme) << ", at most " << settings.maximum_similar_patches
              << " similar patches (0: no cap)... " << std::endl;
  else
    std::cerr << "the default variant... " << std::endl;

  // The demo has no undo stack: the in-place plugins (jet, bilateral) can only be
  // undone by File > Reload Item. A hidden clone is a cheaper and safer way back.
  Scene_points_with_normal_item* backup = nullptr;
  if(keep_copy)
  {
    backup = item->clone();
    backup->setName(tr("%1 (before non-local smoothing)").arg(item->name()));
    backup->setVisible(false);
  }

  QApplication::setOverrideCursor(Qt::BusyCursor);
  CGAL::Real_timer timer;
  timer.start();

  Nonlocal_smoothing_functor functor(points, settings);
  run_with_qprogressdialog(functor, "Non-local position smoothing...", mw);

  QApplication::restoreOverrideCursor();

  const NLS::Statistics& stats = *functor.statistics;
  QString failure;
  if(!functor.error->empty())
    failure = tr("Non-local smoothing failed: %1").arg(QString::fromStdString(*functor.error));
  else if(stats.interrupted)
    failure = tr("Non-local smoothing was cancelled; the points are unchanged.");

  if(!failure.isEmpty())
  {
    delete backup;
    std::cerr << failure.toStdString() << std::endl;
    if(interactive && !stats.interrupted)
      QMessageBox::warning(mw, tr("Non-local smoothing"), failure);
    else if(messages)
      messages->message_warning(failure);
    return false;
  }

  if(backup)
  {
    scene->addItem(backup);
    scene->setSelectedItem(index);
  }

  std::ostringstream report;
  report << "Non-local smoothing: " << stats.iterations_done << " iteration(s) on "
         << stats.number_of_points << " points in " << timer.time() << " s, K = "
         << stats.number_of_neighbors;
  if(settings.paper())
    report << ", paper's variant, theta = " << stats.similarity_threshold;
  report << ", mean displacement " << stats.mean_displacement
         << " (bbox diagonal " << stats.bounding_box_diagonal << ")";
  if(!stats.iterations.empty())
    report << ", mean similar patches " << stats.iterations.front().mean_similar_patches;
  std::cerr << report.str() << std::endl;
  if(messages)
    messages->message_information(QString::fromStdString(report.str()));

  points->invalidate_bounds();
  item->invalidateOpenGLBuffers();
  scene->itemChanged(index);
  return true;
}

void Polyhedron_demo_nonlocal_smoothing_plugin::on_actionNonlocalSmoothing_triggered()
{
  Scene_points_with_normal_item* item = selected_point_set_item();
  if(item == nullptr)
    return;

  const Point_set* points = item->point_set();
  if(points == nullptr)
    return;
  Point_set_demo_nonlocal_smoothing_dialog dialog(mw);
  if(!dialog.exec())
    return;
  smooth(item, dialog.settings(), dialog.keep_copy(), true);
}

bool Polyhedron_demo_nonlocal_smoothing_plugin::smooth_selected_item(int number_of_neighbors,
                                                                     double similarity_threshold,
                                                                     int number_of_iterations,
                                                                     int scheme)
{
  Scene_points_with_normal_item* item = selected_point_set_item();
  if(item == nullptr)
  {
    std::cerr << "nonlocal_smoothing_plugin: the selected item is not a point set" << std::endl;
    return false;
  }
  if(number_of_neighbors < 0)
  {
    std::cerr << "nonlocal_smoothing_plugin: the number of neighbors must be at least 3, or 0 for the "
                 "library's default, not "
              << number_of_neighbors << std::endl;
    return false;
  }
  if(scheme != 1 && scheme != 2)
  {
    std::cerr << "nonlocal_smoothing_plugin: the iteration scheme must be 1 or 2, not "
              << scheme << std::endl;
    return false;
  }
  // The slot's parameters are the paper's (theta, scheme), so it runs the paper's variant.
  Nonlocal_smoothing_settings settings;
  settings.variant = NLS::Variant::PAPER;
  settings.number_of_neighbors = number_of_neighbors;
  settings.similarity_threshold = similarity_threshold;
  settings.number_of_iterations = number_of_iterations;
  settings.scheme = (scheme == 2) ? NLS::Iteration_scheme::REUSE_FIRST_SEARCH
                                  : NLS::Iteration_scheme::RECOMPUTE_SIMILAR_PATCHES;
  return smooth(item, settings, false, false);
}

bool Polyhedron_demo_nonlocal_smoothing_plugin::save_selected_item_as_xyz(QString filename)
{
  Scene_points_with_normal_item* item = selected_point_set_item();
  if(item == nullptr)
  {
    std::cerr << "nonlocal_smoothing_plugin: the selected item is not a point set" << std::endl;
    return false;
  }
  // The same writer as File > Save As .xyz (demo/CMakeLists.txt patches it so that it
  // does not crash on point sets without normals), with the same precision.
  std::ofstream out(filename.toStdString());
  out.precision(std::numeric_limits<double>::digits10 + 2);
  if(!out || !item->write_xyz_point_set(out))
  {
    std::cerr << "nonlocal_smoothing_plugin: cannot write " << filename.toStdString() << std::endl;
    return false;
  }
  return true;
}

#include "Nonlocal_smoothing_plugin.moc"
