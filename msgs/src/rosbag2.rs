//! rosbag2_interfaces' player services, mirrored from their .srv files field for field: what
//! `ros2 bag play` serves as `/rosbag2_player/pause`, `~/set_rate`, `~/seek`, ... and what a
//! user's tools call. A request or response without fields carries rosidl's placeholder byte.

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
