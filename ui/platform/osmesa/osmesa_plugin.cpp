// The plugin entry point: QT_QPA_PLATFORM=osmesa creates an OsmesaIntegration.
#include <qpa/qplatformintegrationplugin.h>

#include "ui/platform/osmesa/osmesa_integration.hpp"

namespace vizir::osmesa {

class OsmesaPlugin : public QPlatformIntegrationPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID QPlatformIntegrationFactoryInterface_iid FILE "osmesa.json")
 public:
  QPlatformIntegration* create(const QString& key, const QStringList&) override {
    return key.compare(QLatin1String("osmesa"), Qt::CaseInsensitive) == 0 ? new OsmesaIntegration
                                                                          : nullptr;
  }
};

}  // namespace vizir::osmesa

#include "osmesa_plugin.moc"
