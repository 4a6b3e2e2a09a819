// Reading input files: every loader (scenario YAML, object catalog, overlay, URDF) names a folder
// or a missing file as such, through core/text_file.h.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/config.h"
#include "core/error.h"
#include "sim/catalog_overlay_loader.h"
#include "sim/object_catalog.h"
#include "sim/urdf_loader.h"

using twin::ConfigNode;
using twin::InputError;

// Every loader of an input file goes through readTextFile: a folder given for any of them is
// called a folder (the catalog and the overlay had said "expected a map with format ...").
TEST(InputFiles, EveryLoaderCallsAFolderAFolder) {
  const std::string dir = ::testing::TempDir() + "twin_config_folder_input";
  std::filesystem::create_directories(dir);
  const auto errorOf = [](const auto& load) {
    try {
      load();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  twin::ObjectCatalog catalog = twin::loadObjectCatalog(twin::defaultCatalogPath());
  for (const std::string& m :
       {errorOf([&] { twin::loadObjectCatalog(dir); }), errorOf([&] { twin::applyCatalogOverlay(catalog, dir); }),
        errorOf([&] { twin::loadUrdf(dir); }), errorOf([&] { ConfigNode::loadFile(dir); })}) {
    EXPECT_NE(m.find(dir + ": is a folder; expected "), std::string::npos) << m;
  }
  const std::string missing = dir + "/missing.yaml";
  const std::string m = errorOf([&] { twin::loadObjectCatalog(missing); });
  EXPECT_NE(m.find(missing + ": cannot open the file (expected the object catalog, a YAML file; does it exist and is it readable?)"),
            std::string::npos)
      << m;
}
