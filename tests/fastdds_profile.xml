<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS profile for rclpy / rclcpp nodes that receive large messages (camera images,
  point clouds) from twinloop. Use it with
      export FASTDDS_DEFAULT_PROFILES_FILE=/path/to/fastdds_profile.xml
  Why: Fast DDS leaves its UDP receive sockets at the OS default size (net.core.rmem_default,
  about 208 KiB on Linux). A 640x480 rgb8 Image is 900 KiB and leaves a RustDDS writer as one
  burst of UDP datagrams, which overflows that buffer: with defaults about 1 in 150 images
  arrived best-effort and 30 in 150 reliable. 4 MiB holds several images. Linux clamps the
  request to net.core.rmem_max, so raise that too:
      sudo sysctl -w net.core.rmem_max=4194304
  Only the receive side is raised on purpose: also raising sendSocketBufferSize to 4 MiB
  made Fast DDS publish 900 KiB images to twinloop in bursts that, under CPU load, caused
  repair storms and stalled reliable delivery after ~130 images (measured with
  tests/interop/large/bench.sh). Builtin transports (shared memory + UDPv4) stay as they are.
-->
<dds xmlns="http://www.eprosima.com">
  <profiles>
    <participant profile_name="twinloop_large_messages" is_default_profile="true">
      <rtps>
        <listenSocketBufferSize>4194304</listenSocketBufferSize>
      </rtps>
    </participant>
  </profiles>
</dds>
