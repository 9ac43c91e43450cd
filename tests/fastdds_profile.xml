<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS profile for rclpy / rclcpp nodes that exchange large messages (camera images,
  point clouds) with twinloop. Use it with
      export FASTDDS_DEFAULT_PROFILES_FILE=/path/to/fastdds_profile.xml
  Why: Fast DDS leaves its UDP sockets at the OS default buffer size (about 208 KiB on
  Linux). One 640x480 rgb8 Image is 900 KiB, which arrives from a RustDDS writer as a burst
  of UDP datagrams and overflows that buffer, so most images are lost. 4 MiB holds several
  images. Linux clamps the request to net.core.rmem_max / wmem_max: raise those too
  (sudo sysctl -w net.core.rmem_max=4194304 net.core.wmem_max=4194304).
  Builtin transports (shared memory + UDPv4) stay as they are.
-->
<dds xmlns="http://www.eprosima.com">
  <profiles>
    <participant profile_name="twinloop_large_messages" is_default_profile="true">
      <rtps>
        <sendSocketBufferSize>4194304</sendSocketBufferSize>
        <listenSocketBufferSize>4194304</listenSocketBufferSize>
      </rtps>
    </participant>
  </profiles>
</dds>
