//! `ros2 bag info`'s report.

use std::fmt;
use std::path::PathBuf;

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TopicCount {
    pub topic: String,
    pub type_name: String,
    pub count: u64,
    pub serialization_format: String,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BagInfo {
    pub files: Vec<PathBuf>,
    pub size_bytes: u64,
    pub ros_distro: Option<String>,
    pub start_ns: u64,
    pub end_ns: u64,
    pub message_count: u64,
    /// Distinct chunk compressions (`none`, `zstd`, `lz4`).
    pub compression: Vec<String>,
    /// Sorted by topic name.
    pub topics: Vec<TopicCount>,
    /// True when the file was cut short (no summary, no data end) and read by a scan.
    pub recovered: bool,
}

impl BagInfo {
    pub fn duration_ns(&self) -> u64 {
        self.end_ns.saturating_sub(self.start_ns)
    }

    /// One report for the files of a split bag (`NAME_0.mcap`, `NAME_1.mcap`, ...).
    pub fn combine(parts: &[BagInfo]) -> BagInfo {
        let with_messages: Vec<&BagInfo> = parts.iter().filter(|p| p.message_count > 0).collect();
        let mut topics: Vec<TopicCount> = Vec::new();
        for t in parts.iter().flat_map(|p| &p.topics) {
            match topics
                .iter_mut()
                .find(|x| x.topic == t.topic && x.type_name == t.type_name)
            {
                Some(x) => x.count += t.count,
                None => topics.push(t.clone()),
            }
        }
        topics.sort_by(|a, b| a.topic.cmp(&b.topic));
        let mut compression: Vec<String> =
            parts.iter().flat_map(|p| p.compression.clone()).collect();
        compression.sort();
        compression.dedup();
        BagInfo {
            files: parts.iter().flat_map(|p| p.files.clone()).collect(),
            size_bytes: parts.iter().map(|p| p.size_bytes).sum(),
            ros_distro: parts.iter().find_map(|p| p.ros_distro.clone()),
            start_ns: with_messages.iter().map(|p| p.start_ns).min().unwrap_or(0),
            end_ns: with_messages.iter().map(|p| p.end_ns).max().unwrap_or(0),
            message_count: parts.iter().map(|p| p.message_count).sum(),
            compression,
            topics,
            recovered: parts.iter().any(|p| p.recovered),
        }
    }
}

/// rosbag2's size format: binary units, one decimal above bytes.
pub fn format_size(bytes: u64) -> String {
    const UNITS: [&str; 5] = ["B", "KiB", "MiB", "GiB", "TiB"];
    let mut size = bytes as f64;
    let mut unit = 0;
    while size >= 1024.0 && unit < UNITS.len() - 1 {
        size /= 1024.0;
        unit += 1;
    }
    if unit == 0 {
        format!("{bytes} B")
    } else {
        format!("{size:.1} {}", UNITS[unit])
    }
}

/// (year, month 1-12, day) of a count of days since 1970-01-01, proleptic Gregorian.
fn civil_date(days: i64) -> (i64, u32, u32) {
    // Shift to an era starting on 0000-03-01 so leap days fall at the end of each year.
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let day_of_era = z.rem_euclid(146_097);
    let year_of_era =
        (day_of_era - day_of_era / 1460 + day_of_era / 36_524 - day_of_era / 146_096) / 365;
    let day_of_year = day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
    let mp = (5 * day_of_year + 2) / 153;
    let day = (day_of_year - (153 * mp + 2) / 5 + 1) as u32;
    let month = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    let year = year_of_era + era * 400 + i64::from(month <= 2);
    (year, month, day)
}

/// `Mon DD YYYY HH:MM:SS.nnnnnnnnn (secs.nnnnnnnnn)`, in UTC.
pub fn format_time_ns(ns: u64) -> String {
    const MONTHS: [&str; 12] = [
        "Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec",
    ];
    let secs = ns / 1_000_000_000;
    let frac = ns % 1_000_000_000;
    let (y, m, d) = civil_date((secs / 86_400) as i64);
    let tod = secs % 86_400;
    let month = MONTHS
        .get(m.saturating_sub(1) as usize)
        .copied()
        .unwrap_or("???");
    format!(
        "{month} {d:>2} {y} {:02}:{:02}:{:02}.{frac:09} ({secs}.{frac:09})",
        tod / 3600,
        tod / 60 % 60,
        tod % 60
    )
}

impl fmt::Display for BagInfo {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const INDENT: &str = "                   ";
        writeln!(f)?;
        for (i, file) in self.files.iter().enumerate() {
            let label = if i == 0 {
                "Files:             "
            } else {
                INDENT
            };
            writeln!(f, "{label}{}", file.display())?;
        }
        writeln!(f, "Bag size:          {}", format_size(self.size_bytes))?;
        writeln!(f, "Storage id:        mcap")?;
        if let Some(distro) = &self.ros_distro {
            writeln!(f, "ROS Distro:        {distro}")?;
        }
        let compression = if self.compression.is_empty() {
            "none".to_string()
        } else {
            self.compression.join(", ")
        };
        writeln!(f, "Compression:       {compression}")?;
        let d = self.duration_ns();
        writeln!(
            f,
            "Duration:          {}.{:09}s",
            d / 1_000_000_000,
            d % 1_000_000_000
        )?;
        writeln!(f, "Start:             {}", format_time_ns(self.start_ns))?;
        writeln!(f, "End:               {}", format_time_ns(self.end_ns))?;
        writeln!(f, "Messages:          {}", self.message_count)?;
        write!(f, "Topic information: ")?;
        if self.topics.is_empty() {
            writeln!(f)?;
        }
        for (i, t) in self.topics.iter().enumerate() {
            let lead = if i == 0 { "" } else { INDENT };
            writeln!(
                f,
                "{lead}Topic: {} | Type: {} | Count: {} | Serialization Format: {}",
                t.topic, t.type_name, t.count, t.serialization_format
            )?;
        }
        if self.recovered {
            writeln!(
                f,
                "Note:              file was cut short; read up to its last complete chunk"
            )?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prints_ros2_bag_info_layout() {
        let tc = |topic: &str, count| TopicCount {
            topic: topic.into(),
            type_name: "std_msgs/msg/String".into(),
            count,
            serialization_format: "cdr".into(),
        };
        let info = BagInfo {
            files: vec!["run.mcap".into()],
            size_bytes: 3 << 20,
            ros_distro: Some("kilted".into()),
            start_ns: 1_704_067_200_000_000_000,
            end_ns: 1_704_067_201_500_000_000,
            message_count: 5,
            compression: vec!["zstd".into()],
            topics: vec![tc("/a", 2), tc("/b", 3)],
            recovered: false,
        };
        let want = "\nFiles:             run.mcap\nBag size:          3.0 MiB\nStorage id:        mcap\nROS Distro:        kilted\nCompression:       zstd\nDuration:          1.500000000s\nStart:             Jan  1 2024 00:00:00.000000000 (1704067200.000000000)\nEnd:               Jan  1 2024 00:00:01.500000000 (1704067201.500000000)\nMessages:          5\nTopic information: Topic: /a | Type: std_msgs/msg/String | Count: 2 | Serialization Format: cdr\n                   Topic: /b | Type: std_msgs/msg/String | Count: 3 | Serialization Format: cdr\n";
        assert_eq!(info.to_string(), want);
    }

    #[test]
    fn dates_and_sizes() {
        assert_eq!(
            format_time_ns(0),
            "Jan  1 1970 00:00:00.000000000 (0.000000000)"
        );
        assert_eq!(
            format_time_ns(1_704_067_200_123_456_789),
            "Jan  1 2024 00:00:00.123456789 (1704067200.123456789)"
        );
        // 2024-02-29 12:34:56 UTC: a leap day.
        assert_eq!(
            &format_time_ns(1_709_210_096_000_000_000)[..20],
            "Feb 29 2024 12:34:56"
        );
        assert_eq!(format_size(512), "512 B");
        assert_eq!(format_size(1536), "1.5 KiB");
        assert_eq!(format_size(3 << 30), "3.0 GiB");
    }
}
