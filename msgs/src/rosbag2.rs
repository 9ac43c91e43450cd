//! rosbag2_interfaces' player and recorder services and the recorder's split event, mirrored
//! from their .srv/.msg files field for field: what `ros2 bag play` serves as
//! `/rosbag2_player/pause`, `~/set_rate`, `~/seek`, ..., what `ros2 bag record` serves as
//! `/rosbag2_recorder/pause`, `~/split_bagfile`, `~/snapshot`, and what a user's tools call. A request or response without fields carries rosidl's placeholder byte.

use crate::{RosMessage, RosService, Time};
use serde::{Deserialize, Serialize};

/// One half of a service: a struct with the .srv's fields (or rosidl's placeholder byte when it
/// has none) and its full type name.
macro_rules! half {
    ($name:ident, $type_name:literal) => {
        half!($name, $type_name, structure_needs_at_least_one_member: u8);
    };
    ($name:ident, $type_name:literal, $($field:ident: $ty:ty),+) => {
        #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
        pub struct $name {
            $(pub $field: $ty),+
        }
        impl RosMessage for $name {
            const TYPE_NAME: &'static str = $type_name;
        }
        impl ros2_client::Message for $name {}
    };
}

macro_rules! service {
    ($srv:ident, $req:ident, $resp:ident) => {
        pub struct $srv;
        impl RosService for $srv {
            type Request = $req;
            type Response = $resp;
            const TYPE_NAME: &'static str = concat!("rosbag2_interfaces/srv/", stringify!($srv));
        }
    };
}

half!(PauseRequest, "rosbag2_interfaces/srv/Pause_Request");
half!(PauseResponse, "rosbag2_interfaces/srv/Pause_Response");
service!(Pause, PauseRequest, PauseResponse);
half!(ResumeRequest, "rosbag2_interfaces/srv/Resume_Request");
half!(ResumeResponse, "rosbag2_interfaces/srv/Resume_Response");
service!(Resume, ResumeRequest, ResumeResponse);
half!(
    TogglePausedRequest,
    "rosbag2_interfaces/srv/TogglePaused_Request"
);
half!(
    TogglePausedResponse,
    "rosbag2_interfaces/srv/TogglePaused_Response"
);
service!(TogglePaused, TogglePausedRequest, TogglePausedResponse);
half!(IsPausedRequest, "rosbag2_interfaces/srv/IsPaused_Request");
half!(IsPausedResponse, "rosbag2_interfaces/srv/IsPaused_Response", paused: bool);
service!(IsPaused, IsPausedRequest, IsPausedResponse);
half!(GetRateRequest, "rosbag2_interfaces/srv/GetRate_Request");
half!(GetRateResponse, "rosbag2_interfaces/srv/GetRate_Response", rate: f64);
service!(GetRate, GetRateRequest, GetRateResponse);
half!(SetRateRequest, "rosbag2_interfaces/srv/SetRate_Request", rate: f64);
half!(SetRateResponse, "rosbag2_interfaces/srv/SetRate_Response", success: bool);
service!(SetRate, SetRateRequest, SetRateResponse);
half!(PlayNextRequest, "rosbag2_interfaces/srv/PlayNext_Request");
half!(PlayNextResponse, "rosbag2_interfaces/srv/PlayNext_Response", success: bool);
service!(PlayNext, PlayNextRequest, PlayNextResponse);
// num_messages: zero bursts the rest of the bag.
half!(BurstRequest, "rosbag2_interfaces/srv/Burst_Request", num_messages: u64);
half!(BurstResponse, "rosbag2_interfaces/srv/Burst_Response", actually_burst: u64);
service!(Burst, BurstRequest, BurstResponse);
half!(SeekRequest, "rosbag2_interfaces/srv/Seek_Request", time: Time);
half!(SeekResponse, "rosbag2_interfaces/srv/Seek_Response", success: bool);
service!(Seek, SeekRequest, SeekResponse);

half!(
    SplitBagfileRequest,
    "rosbag2_interfaces/srv/SplitBagfile_Request"
);
half!(
    SplitBagfileResponse,
    "rosbag2_interfaces/srv/SplitBagfile_Response"
);
service!(SplitBagfile, SplitBagfileRequest, SplitBagfileResponse);
half!(SnapshotRequest, "rosbag2_interfaces/srv/Snapshot_Request");
half!(SnapshotResponse, "rosbag2_interfaces/srv/Snapshot_Response", success: bool);
service!(Snapshot, SnapshotRequest, SnapshotResponse);

/// What the recorder publishes on `events/write_split` after each split.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct WriteSplitEvent {
    pub closed_file: String,
    pub opened_file: String,
    /// The recorder's fully qualified node name.
    pub node_name: String,
}
impl RosMessage for WriteSplitEvent {
    const TYPE_NAME: &'static str = "rosbag2_interfaces/msg/WriteSplitEvent";
}
impl ros2_client::Message for WriteSplitEvent {}

const EMPTY: &str = "uint8 structure_needs_at_least_one_member\n";

/// Field lists of the .srv halves, by full type name.
pub(crate) const DEFINITIONS: &[(&str, &str)] = &[
    ("rosbag2_interfaces/srv/Pause_Request", EMPTY),
    ("rosbag2_interfaces/srv/Pause_Response", EMPTY),
    ("rosbag2_interfaces/srv/Resume_Request", EMPTY),
    ("rosbag2_interfaces/srv/Resume_Response", EMPTY),
    ("rosbag2_interfaces/srv/TogglePaused_Request", EMPTY),
    ("rosbag2_interfaces/srv/TogglePaused_Response", EMPTY),
    ("rosbag2_interfaces/srv/IsPaused_Request", EMPTY),
    ("rosbag2_interfaces/srv/IsPaused_Response", "bool paused\n"),
    ("rosbag2_interfaces/srv/GetRate_Request", EMPTY),
    ("rosbag2_interfaces/srv/GetRate_Response", "float64 rate\n"),
    ("rosbag2_interfaces/srv/SetRate_Request", "float64 rate\n"),
    ("rosbag2_interfaces/srv/SetRate_Response", "bool success\n"),
    ("rosbag2_interfaces/srv/PlayNext_Request", EMPTY),
    ("rosbag2_interfaces/srv/PlayNext_Response", "bool success\n"),
    (
        "rosbag2_interfaces/srv/Burst_Request",
        "uint64 num_messages\n",
    ),
    (
        "rosbag2_interfaces/srv/Burst_Response",
        "uint64 actually_burst\n",
    ),
    (
        "rosbag2_interfaces/srv/Seek_Request",
        "builtin_interfaces/Time time\n",
    ),
    ("rosbag2_interfaces/srv/Seek_Response", "bool success\n"),
    ("rosbag2_interfaces/srv/SplitBagfile_Request", EMPTY),
    ("rosbag2_interfaces/srv/SplitBagfile_Response", EMPTY),
    ("rosbag2_interfaces/srv/Snapshot_Request", EMPTY),
    ("rosbag2_interfaces/srv/Snapshot_Response", "bool success\n"),
    (
        "rosbag2_interfaces/msg/WriteSplitEvent",
        "string closed_file\nstring opened_file\nstring node_name\n",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn halves_are_their_fields_on_the_wire() {
        let cdr = crate::to_cdr(&SetRateRequest { rate: 2.5 }).unwrap();
        let back: SetRateRequest = crate::from_cdr(&cdr).unwrap();
        assert_eq!(back.rate, 2.5);
        assert_eq!(cdr.len(), 4 + 8, "encapsulation header and one float64");
        let empty = crate::to_cdr(&PauseRequest::default()).unwrap();
        assert_eq!(empty.len(), 4 + 1);
        for (name, _) in DEFINITIONS {
            assert!(crate::schema::definition(name).is_some(), "{name}");
        }
        assert_eq!(
            <Seek as RosService>::TYPE_NAME,
            "rosbag2_interfaces/srv/Seek"
        );
        assert_eq!(
            SeekRequest::TYPE_NAME,
            "rosbag2_interfaces/srv/Seek_Request"
        );
    }
}
