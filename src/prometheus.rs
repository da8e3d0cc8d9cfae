//! The Prometheus text exposition format (version 0.0.4), written: the server's `/metrics`
//! and a Redis worker's both come out of here. Depends on nothing of the crate.

use std::fmt::{Display, Write};

/// The content type of what `Exposition::finish` returns.
pub const CONTENT_TYPE: &str = "text/plain; version=0.0.4";

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Counter,
    Gauge,
}

/// A page of metrics, each with its help and type lines, then its samples.
#[derive(Default)]
pub struct Exposition(String);

impl Exposition {
    pub fn new() -> Self {
        Exposition::default()
    }

    /// A metric of one sample, without labels.
    pub fn one(&mut self, name: &str, kind: Kind, help: &str, value: impl Display) -> &mut Self {
        self.head(name, kind, help);
        let _ = writeln!(self.0, "{name} {value}");
        self
    }

    /// A metric of one sample per value of label `label`.
    pub fn by<V: Display>(
        &mut self,
        name: &str,
        kind: Kind,
        help: &str,
        label: &str,
        samples: impl IntoIterator<Item = (impl AsRef<str>, V)>,
    ) -> &mut Self {
        self.head(name, kind, help);
        for (l, v) in samples {
            let _ = writeln!(self.0, "{name}{{{label}=\"{}\"}} {v}", escape(l.as_ref()));
        }
        self
    }

    pub fn finish(self) -> String {
        self.0
    }

    fn head(&mut self, name: &str, kind: Kind, help: &str) {
        let kind = match kind {
            Kind::Counter => "counter",
            Kind::Gauge => "gauge",
        };
        let _ = writeln!(
            self.0,
            "# HELP {name} {}\n# TYPE {name} {kind}",
            help_escape(help)
        );
    }
}

/// A label value as the format writes it: backslash, double quote and line feed escaped.
fn escape(v: &str) -> String {
    v.replace('\\', "\\\\")
        .replace('"', "\\\"")
        .replace('\n', "\\n")
}

/// A help text: backslash and line feed escaped.
fn help_escape(v: &str) -> String {
    v.replace('\\', "\\\\").replace('\n', "\\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metrics_are_written_in_the_text_format() {
        let mut e = Exposition::new();
        e.one("a_total", Kind::Counter, "As.", 3).by(
            "b",
            Kind::Gauge,
            "Bs\nby c.",
            "c",
            [("x", 1.5), ("y\"\\", 2.0)],
        );
        assert_eq!(
            e.finish(),
            "# HELP a_total As.\n# TYPE a_total counter\na_total 3\n\
             # HELP b Bs\\nby c.\n# TYPE b gauge\nb{c=\"x\"} 1.5\nb{c=\"y\\\"\\\\\"} 2\n"
        );
    }
}
