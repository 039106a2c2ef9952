// Our IDL is standard on the wire: a Cyclone DDS reader built by idlc from the
// same idl/ files reads what a Fast DDS writer of our generated types sends,
// field by field (cyclone_reader.c). The Fast DDS participant is made by the
// runtime's participant_qos(), so these settings are tested against a second
// implementation too. UDP only, on 127.0.0.1, unicast discovery.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <string>
#include <vector>

#include "core/runtime/dds_settings.h"
#include "core/type_info.h"
#include "flisp/msg/imu.h"
#include "flisp/msg/point_cloud.h"
#include "tests/interop/interop_samples.h"
#include "tests/support/child_process.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
using flisp::core::QoS;
using flisp::core::TypeInfo;
using namespace std::chrono_literals;

constexpr auto kDiscoveryTimeout = 60s;
constexpr auto kDeliveryTimeout = 60s;

// Cyclone on loopback only, no multicast (lo may not carry it), discovery by
// unicast to the well-known ports of participant indices 0..32 on 127.0.0.1.
const char* const kCycloneConfig =
    "<CycloneDDS><Domain id=\"any\">"
    "<General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
    "<Internal><SocketReceiveBufferSize max=\"4MiB\"/></Internal>"
    "<Tracing><Verbosity>warning</Verbosity><OutputFile>stderr</OutputFile></Tracing>"
    "</Domain></CycloneDDS>";

flisp::msg::Header header(uint32_t seq, const char* frame) {
  flisp::msg::Header h;
  h.stamp().sec(interop_stamp_sec(seq));
  h.stamp().nanosec(interop_stamp_nanosec(seq));
  h.frame_id(frame);
  h.seq(seq);
  return h;
}

flisp::msg::Imu make_imu(uint32_t seq) {
  flisp::msg::Imu imu;
  imu.header(header(seq, "imu_link"));
  imu.orientation().x(interop_imu_value(seq, 0, 0));
  imu.orientation().y(interop_imu_value(seq, 0, 1));
  imu.orientation().z(interop_imu_value(seq, 0, 2));
  imu.orientation().w(interop_imu_value(seq, 0, 3));
  imu.angular_velocity().x(interop_imu_value(seq, 2, 0));
  imu.angular_velocity().y(interop_imu_value(seq, 2, 1));
  imu.angular_velocity().z(interop_imu_value(seq, 2, 2));
  imu.linear_acceleration().x(interop_imu_value(seq, 4, 0));
  imu.linear_acceleration().y(interop_imu_value(seq, 4, 1));
  imu.linear_acceleration().z(interop_imu_value(seq, 4, 2));
  for (unsigned i = 0; i < 9; ++i) {
    imu.orientation_covariance()[i] = interop_imu_value(seq, 1, i);
    imu.angular_velocity_covariance()[i] = interop_imu_value(seq, 3, i);
    imu.linear_acceleration_covariance()[i] = interop_imu_value(seq, 5, i);
  }
  return imu;
}

flisp::msg::PointCloud make_cloud(uint32_t seq) {
  flisp::msg::PointCloud cloud;
  cloud.header(header(seq, "os_lidar"));
  cloud.height(INTEROP_CLOUD_HEIGHT);
  cloud.width(INTEROP_CLOUD_WIDTH);
  for (unsigned i = 0; i < INTEROP_CLOUD_FIELD_COUNT; ++i) {
    flisp::msg::PointField field;
    field.name(interop_field_name(i));
    field.offset(4 * i);
    field.datatype(flisp::msg::POINT_FIELD_FLOAT32);
    field.count(1);
    cloud.fields().push_back(field);
  }
  cloud.is_bigendian(false);
  cloud.point_step(INTEROP_CLOUD_POINT_STEP);
  cloud.row_step(INTEROP_CLOUD_POINT_STEP * INTEROP_CLOUD_WIDTH);
  cloud.data().resize(INTEROP_CLOUD_BYTES);
  for (uint32_t i = 0; i < INTEROP_CLOUD_BYTES; ++i) cloud.data()[i] = interop_cloud_byte(seq, i);
  cloud.is_dense(seq % 2 == 0);
  return cloud;
}

// A Fast DDS participant with one writer per topic, deleted on scope exit.
class FastDdsSide {
 public:
  FastDdsSide() {
    flisp::core::TransportSpec transport;
    transport.shared_memory = false;
    transport.interfaces = {"127.0.0.1"};
    transport.peers = {"127.0.0.1"};
    transport.multicast_discovery = false;
    participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(
        INTEROP_DOMAIN_ID,
        flisp::core::runtime::participant_qos(
            transport, "interop_fastdds_writer",
            flisp::core::runtime::participant_user_data("localhost", "interop_cyclone", getpid())));
    REQUIRE(participant_ != nullptr);
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    REQUIRE(publisher_ != nullptr);
  }
  ~FastDdsSide() {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  FastDdsSide(const FastDdsSide&) = delete;
  FastDdsSide& operator=(const FastDdsSide&) = delete;

  fdds::DataWriter* writer(const TypeInfo& type, const char* topic_name, uint32_t depth) {
    fdds::TypeSupport support(type.make_type_support());
    // No TypeObject/TypeInformation: Cyclone 0.10 rejects Fast DDS 2.9's.
    support->auto_fill_type_information(false);
    support->auto_fill_type_object(false);
    REQUIRE(support.register_type(participant_) == ReturnCode_t::RETCODE_OK);
    fdds::Topic* topic =
        participant_->create_topic(topic_name, type.dds_type_name, fdds::TOPIC_QOS_DEFAULT);
    REQUIRE(topic != nullptr);
    // RELIABLE, and TRANSIENT_LOCAL with room for every sample: a VOLATILE
    // Cyclone reader drops samples written before the first heartbeat it sees.
    QoS qos;
    qos.durability = flisp::core::Durability::kTransientLocal;
    qos.depth = depth;
    const std::string idl(type.idl_text);
    fdds::DataWriter* writer = publisher_->create_datawriter(
        topic, flisp::core::runtime::writer_qos(qos, std::vector<uint8_t>(idl.begin(), idl.end())));
    REQUIRE(writer != nullptr);
    return writer;
  }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
};

bool matched(fdds::DataWriter* writer) {
  fdds::PublicationMatchedStatus status;
  return writer->get_publication_matched_status(status) == ReturnCode_t::RETCODE_OK &&
         status.current_count > 0;
}

}  // namespace

TEST_CASE("a Cyclone DDS reader reads our Imu and 1 MiB PointCloud from Fast DDS", "[interop]") {
  const TypeInfo& imu_type = flisp::core::type_info<flisp::msg::Imu>();
  const TypeInfo& cloud_type = flisp::core::type_info<flisp::msg::PointCloud>();

  // Started before any DDS thread exists in this process (fork).
  flisp::test::ChildProcess reader(
      {FLISP_CYCLONE_READER, imu_type.dds_type_name, cloud_type.dds_type_name},
      {std::string("CYCLONEDDS_URI=") + kCycloneConfig});

  {
    FastDdsSide fast_dds;
    fdds::DataWriter* imu_writer = fast_dds.writer(imu_type, INTEROP_IMU_TOPIC, INTEROP_IMU_COUNT);
    fdds::DataWriter* cloud_writer =
        fast_dds.writer(cloud_type, INTEROP_CLOUD_TOPIC, INTEROP_CLOUD_COUNT);

    // Both directions matched before writing: the Cyclone reader says so, and
    // our writers see it.
    INFO("Cyclone reader output:\n" << reader.output());
    REQUIRE(reader.wait_for_output("INTEROP_READY", kDiscoveryTimeout));
    REQUIRE(flisp::test::wait_until(
        [&] { return matched(imu_writer) && matched(cloud_writer); }, kDiscoveryTimeout));

    for (uint32_t seq = 0; seq < INTEROP_IMU_COUNT; ++seq) {
      flisp::msg::Imu imu = make_imu(seq);
      REQUIRE(imu_writer->write(&imu));
    }
    for (uint32_t seq = 0; seq < INTEROP_CLOUD_COUNT; ++seq) {
      flisp::msg::PointCloud cloud = make_cloud(seq);
      REQUIRE(cloud_writer->write(&cloud));
    }
    const eprosima::fastrtps::Duration_t ack_timeout(
        static_cast<int32_t>(std::chrono::seconds(kDeliveryTimeout).count()), 0);
    CHECK(imu_writer->wait_for_acknowledgments(ack_timeout) == ReturnCode_t::RETCODE_OK);
    CHECK(cloud_writer->wait_for_acknowledgments(ack_timeout) == ReturnCode_t::RETCODE_OK);
  }

  const int status = reader.wait_exit(kDeliveryTimeout);
  INFO("Cyclone reader output:\n" << reader.output());
  CHECK(reader.count_matches("INTEROP_PASS") == 1);
  REQUIRE(status == 0);
}
