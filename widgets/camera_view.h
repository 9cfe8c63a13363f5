// An image with toggleable overlay layers, scaled to fit with its aspect
// ratio kept. Used for the colour camera and the colour-mapped depth image.
#pragma once

#include <QImage>
#include <QMap>
#include <QPointF>
#include <QRectF>
#include <QStringList>
#include <QWidget>

#include "widgets/overlay_types.h"

class QToolBar;

namespace attendant::widgets {

// GUI thread only.
class CameraView : public QWidget {
  Q_OBJECT

 public:
  explicit CameraView(const QString& title, QWidget* parent = nullptr);

  void setImage(const QImage& image);
  const QImage& image() const { return image_; }
  // Replaces the layer of the same name (adds it, visible, the first time).
  void setLayer(const OverlayLayer& layer);
  void clearLayer(const QString& name);
  void setLayerVisible(const QString& name, bool visible);
  bool layerVisible(const QString& name) const;
  QStringList layerNames() const { return layer_order_; }
  // What the layer of that name draws (empty for an unknown name).
  OverlayLayer layer(const QString& name) const { return layers_.value(name); }
  // Shown over the image (e.g. "no image yet", "disconnected").
  void setBanner(const QString& text);

  // Where image pixel `pixel` is drawn, in widget coordinates of the canvas.
  QPointF imageToWidget(const QPointF& pixel) const;
  QWidget* canvas() const;

 signals:
  void layerVisibilityChanged(const QString& name, bool visible);
  // A click on the image, in image pixels (for picking a person).
  void imageClicked(const QPointF& pixel);

 private:
  class Canvas;
  friend class Canvas;

  QRectF imageRect() const;
  void paintCanvas(QPainter& painter);
  void addLayerToggle(const QString& name);

  Canvas* canvas_ = nullptr;
  QToolBar* toolbar_ = nullptr;
  QString title_;
  QString banner_;
  QImage image_;
  QMap<QString, OverlayLayer> layers_;
  QMap<QString, bool> visible_;
  QStringList layer_order_;
};

}  // namespace attendant::widgets
