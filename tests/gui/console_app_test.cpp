// The `attendant` executable: command-line errors and --screenshot.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QSet>

#include "tests/support/test_paths.h"
#include "tests/widgets/qt_test_app.h"

namespace attendant {
namespace {

struct ConsoleRun {
  int exit_code = -1;
  QString output;
};

ConsoleRun runConsole(const QStringList& arguments, int timeout_ms) {
  attendant::testing::qtTestApp();
  QProcess process;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  // Under xvfb-run the console uses the X server like an operator's; without
  // a display it falls back to the offscreen platform.
  if (env.contains("DISPLAY") && !env.value("DISPLAY").isEmpty()) {
    env.remove("QT_QPA_PLATFORM");
  } else {
    env.insert("QT_QPA_PLATFORM", "offscreen");
  }
  process.setProcessEnvironment(env);
  process.setProcessChannelMode(QProcess::MergedChannels);
  process.setWorkingDirectory(QString::fromStdString(attendant::testing::sourceDir()));
  process.start(ATTENDANT_CONSOLE_EXE, arguments);
  if (!process.waitForFinished(timeout_ms)) {
    process.kill();
    process.waitForFinished();
    return {-2, QString::fromLocal8Bit(process.readAll())};
  }
  return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -3,
          QString::fromLocal8Bit(process.readAll())};
}

TEST(ConsoleAppTest, UsageErrorsExitWithCode2AndAMessage) {
  const ConsoleRun unknown = runConsole({"--no-such-option"}, 20000);
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output.toStdString();
  const ConsoleRun missing = runConsole({"--scenario", "/nonexistent/scenario.yaml"}, 20000);
  EXPECT_EQ(missing.exit_code, 2) << missing.output.toStdString();
  EXPECT_TRUE(missing.output.contains("scenario")) << missing.output.toStdString();
  const ConsoleRun bad_key = runConsole({"--set", "no.such.key=1"}, 20000);
  EXPECT_EQ(bad_key.exit_code, 2) << bad_key.output.toStdString();
  EXPECT_TRUE(bad_key.output.contains("no.such.key")) << bad_key.output.toStdString();
  const ConsoleRun lone = runConsole({"--screenshot", "x.png"}, 20000);
  EXPECT_EQ(lone.exit_code, 2) << lone.output.toStdString();
  // An unknown 3D layer names the layers there are.
  const ConsoleRun layer = runConsole({"--hide-layer", "walls"}, 20000);
  EXPECT_EQ(layer.exit_code, 2) << layer.output.toStdString();
  EXPECT_TRUE(layer.output.contains("map")) << layer.output.toStdString();
  // So does an unknown dock, with the docks there are.
  const ConsoleRun dock = runConsole({"--raise-dock", "gaitt"}, 20000);
  EXPECT_EQ(dock.exit_code, 2) << dock.output.toStdString();
  EXPECT_TRUE(dock.output.contains("'gaitt' names no dock")) << dock.output.toStdString();
  EXPECT_TRUE(dock.output.contains("attitude (Attitude monitor)")) << dock.output.toStdString();
}

TEST(ConsoleAppTest, ConnectErrorsNameTheProblem) {
  const ConsoleRun both = runConsole(
      {"--connect", "tcp://127.0.0.1:7400", "--scenario", "sessions/scenarios/default.yaml"},
      20000);
  EXPECT_EQ(both.exit_code, 2) << both.output.toStdString();
  EXPECT_TRUE(both.output.contains("--scenario")) << both.output.toStdString();
  const ConsoleRun lone_keys = runConsole({"--keys", "."}, 20000);
  EXPECT_EQ(lone_keys.exit_code, 2) << lone_keys.output.toStdString();
  const ConsoleRun scheme = runConsole({"--connect", "udp://127.0.0.1:7400"}, 20000);
  EXPECT_EQ(scheme.exit_code, 2) << scheme.output.toStdString();
  EXPECT_TRUE(scheme.output.contains("--connect")) << scheme.output.toStdString();
  const ConsoleRun no_keys =
      runConsole({"--connect", "tcp://127.0.0.1:7400", "--keys", "README.md"}, 20000);
  EXPECT_EQ(no_keys.exit_code, 2) << no_keys.output.toStdString();
  // Nothing listens on the discard port: the console says so and exits 1.
  const ConsoleRun silent = runConsole({"--connect", "tcp://127.0.0.1:9"}, 30000);
  EXPECT_EQ(silent.exit_code, 1) << silent.output.toStdString();
  EXPECT_TRUE(silent.output.contains("no answer from a backend at tcp://127.0.0.1:9"))
      << silent.output.toStdString();
}

TEST(ConsoleAppTest, ScreenshotAfterSimulatedSecondsIsSavedAndNotUniform) {
  QDir().mkpath(ATTENDANT_SCREENSHOT_DIR);
  const QString path = QString(ATTENDANT_SCREENSHOT_DIR) + "/console.png";
  QFile::remove(path);
  const ConsoleRun run = runConsole({"--screenshot", path, "--screenshot-after", "2"}, 180000);
  ASSERT_EQ(run.exit_code, 0) << run.output.toStdString();
  QImage image(path);
  ASSERT_FALSE(image.isNull()) << path.toStdString();
  EXPECT_GE(image.width(), 800);
  EXPECT_GE(image.height(), 600);
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 7) {
    for (int x = 0; x < image.width(); x += 7) colours.insert(image.pixel(x, y));
  }
  EXPECT_GT(colours.size(), 50) << "the screenshot looks uniform";
}

TEST(ConsoleAppTest, SessionErrorsExitWithCode2AndAMessage) {
  const ConsoleRun missing = runConsole({"--session", "/nonexistent/run.mcap"}, 20000);
  EXPECT_EQ(missing.exit_code, 2) << missing.output.toStdString();
  EXPECT_TRUE(missing.output.contains("session")) << missing.output.toStdString();
  // Not an MCAP file at all.
  const ConsoleRun bad = runConsole({"--session", "README.md"}, 20000);
  EXPECT_EQ(bad.exit_code, 2) << bad.output.toStdString();
  EXPECT_TRUE(bad.output.contains("README.md")) << bad.output.toStdString();
  const ConsoleRun mode = runConsole({"--session", "README.md", "--replay", "backwards"}, 20000);
  EXPECT_EQ(mode.exit_code, 2) << mode.output.toStdString();
  EXPECT_TRUE(mode.output.contains("view")) << mode.output.toStdString();
}

TEST(ConsoleAppTest, RecordALiveRunThenReviewItWithAScreenshot) {
  QDir().mkpath(ATTENDANT_SCREENSHOT_DIR);
  // About 10 MB per simulated second (camera frames): scratch, not the screenshot directory.
  const QString session = QString::fromStdString(
      attendant::testing::scratchDir("console_app_review") + "/recorded_live.mcap");
  const QString live_shot = QString(ATTENDANT_SCREENSHOT_DIR) + "/console_recording.png";
  const QString review_shot = QString(ATTENDANT_SCREENSHOT_DIR) + "/console_review_app.png";
  QFile::remove(session);
  QFile::remove(review_shot);
  const ConsoleRun live =
      runConsole({"--scenario", "sessions/scenarios/wheelchair_human_led.yaml", "--record", session,
                  "--screenshot", live_shot, "--screenshot-after", "2.5"},
                 180000);
  ASSERT_EQ(live.exit_code, 0) << live.output.toStdString();
  ASSERT_GT(QFile(session).size(), 10000) << live.output.toStdString();

  const ConsoleRun review = runConsole(
      {"--session", session, "--screenshot", review_shot, "--screenshot-after", "2"}, 180000);
  ASSERT_EQ(review.exit_code, 0) << review.output.toStdString();
  EXPECT_TRUE(review.output.contains("at 2 s")) << review.output.toStdString();
  QImage image(review_shot);
  ASSERT_FALSE(image.isNull());
  EXPECT_GE(image.width(), 800);
}

}  // namespace
}  // namespace attendant
