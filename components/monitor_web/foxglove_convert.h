// Our IDL types as Foxglove messages (their serialized protobuf, for the
// channels of the Foxglove WebSocket server), and the schema those channels
// advertise.
#pragma once

#include <cstddef>
#include <string>

#include "flisp/msg/detections.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/log.h"
#include "flisp/msg/path.h"
#include "flisp/msg/point_cloud.h"
#include "flisp/msg/uav_track.h"

namespace flisp::monitor_web {

/// The FileDescriptorSet of every Foxglove schema we build (compiled by
/// protoc at build time, google/protobuf/timestamp.proto included), as bytes.
std::string foxglove_descriptor_set_bytes();

/// foxglove.PointCloud: the points select_points() keeps, each copied whole
/// (point_stride = the cloud's point_step); every field of a numeric type
/// becomes a PackedElementField, a field of count n > 1 becomes n fields
/// "name[0]".."name[n-1]". Throws std::invalid_argument for an inconsistent
/// or big-endian cloud (Foxglove reads little-endian).
std::string to_foxglove_point_cloud(const msg::PointCloud& cloud, std::size_t point_budget);

/// foxglove.PosesInFrame: the path's poses in header.frame_id (each pose's
/// own header is not carried: a planned path has one frame).
std::string to_foxglove_poses_in_frame(const msg::Path& path);

/// foxglove.FrameTransform from header.frame_id (parent) to child_frame_id:
/// the odometry's pose.
std::string to_foxglove_frame_transform(const msg::Odometry& odometry);

/// foxglove.SceneUpdate with one entity, id "uav_track", in header.frame_id:
/// a cube at the tracked position, ±1 sigma of its covariance per axis (at
/// least kMinTrackBoxM), coloured by state (tracking green, coasting amber,
/// lost red, searching grey); a line along the velocity over 1 s; metadata
/// "state" and "time_since_measurement_s".
std::string to_foxglove_uav_track(const msg::UavTrack& track);
inline constexpr double kMinTrackBoxM = 0.3;

/// foxglove.SceneUpdate replacing the channel's scene: a deletion of every
/// earlier entity (type ALL, at the message's stamp), then one entity per
/// detection, id "<source>/<index>", in header.frame_id: a cube with the
/// detection's pose and size coloured by kind (obstacle orange, person red,
/// gate violet; alpha 0.5), and a text label above it (billboard, 14 px,
/// "<kind> <confidence>: <label>"); metadata "kind", "confidence", "points".
std::string to_foxglove_detections(const msg::Detections& detections);

/// "obstacle", "person", "gate".
const char* detection_kind_name(msg::DetectionKind kind);

/// foxglove.Log: level mapped, name "host/process/component" (empty parts left out).
std::string to_foxglove_log(const msg::LogRecord& record);

}  // namespace flisp::monitor_web
