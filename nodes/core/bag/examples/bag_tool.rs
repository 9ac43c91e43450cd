//! Minimal front end to the library until `twinloop bag` wires it: `bag_tool info FILE...`
//! prints what `ros2 bag info` does (several files: one split bag); `bag_tool recover IN OUT`.
use twinloop_bag::{recover, BagInfo, BagReader, WriterOptions};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.split_first() {
        Some((cmd, files)) if cmd == "info" && !files.is_empty() => {
            let parts = files
                .iter()
                .map(|f| BagReader::open(f).map(|b| b.info()))
                .collect::<Result<Vec<_>, _>>()?;
            print!("{}", BagInfo::combine(&parts));
        }
        Some((cmd, [input, output])) if cmd == "recover" => {
            let r = recover(input, output, WriterOptions::default())?;
            println!("recovered {} messages into {output}", r.messages);
            if let Some(scan) = r.scan {
                println!(
                    "input: {} of {} bytes usable; {}",
                    scan.valid_bytes,
                    scan.file_bytes,
                    scan.stopped_because.unwrap_or_default()
                );
            }
            for t in r.skipped_topics {
                println!("skipped {t}");
            }
        }
        _ => return Err("usage: bag_tool info FILE... | bag_tool recover IN OUT".into()),
    }
    Ok(())
}
