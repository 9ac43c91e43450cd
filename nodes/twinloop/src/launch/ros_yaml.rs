//! launch_ros's YAML frontend (`launch:` at the top), translated to the launch description
//! that `spec::parse` checks and turns into command lines.
//!
//! Entities: `arg` (`name`, `default`, `description`), `let`, `set_env`, `node` (`pkg`, `exec`,
//! `name`, `namespace`, `args`, `param` (values, nested `param`, `from` files), `remap`, `env`,
//! `respawn`, `on_exit: shutdown`, `output`), `executable` (`cmd`, `name`, `env`, `respawn`,
//! `on_exit`, `output`), `include` (`file`, `arg`), `group` (`scoped`, `children`) and
//! `push-ros-namespace`; `if` / `unless` on each. Substitutions: `$(var)`, `$(env NAME
//! [DEFAULT])`, `$(dirname)`, `$(filename)`, `$(find-pkg-share twinloop)`, `$(not)`, `$(and)`,
//! `$(or)`, `$(equals)`, `$(not-equals)`. Anything else is refused by name, as ros2 launch
//! refuses keys it does not know.
//!
//! `pkg: twinloop` nodes are twinloop subcommands (`exec: twin`; `exec: bag` with `args:
//! "record ..."`); a node without `pkg` is a program on PATH. Restarts: `respawn: true`
//! restarts on every exit, as launch does; `respawn: on-failure` (twinloop's extension, which
//! ros2 launch does not read) only after a failure.

use serde_yaml::{Mapping, Value};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// True for a document in launch_ros's YAML layout.
pub fn is_ros_launch(doc: &Value) -> bool {
    doc.as_mapping()
        .is_some_and(|m| m.len() == 1 && m.contains_key("launch"))
}

#[derive(Clone)]
struct Scope {
    vars: BTreeMap<String, String>,
    env: BTreeMap<String, String>,
    namespace: String,
    file: PathBuf,
}

struct Out {
    nodes: Vec<Value>,
    declared: Vec<String>,
    args: Mapping,
    depth: usize,
}

/// Translates `doc` (read from `path`) with `overrides` for its `arg`s into a document in
/// twinloop's layout: `args` as resolved, every node with literal values.
pub fn translate(
    doc: &Value,
    path: &Path,
    overrides: &BTreeMap<String, String>,
) -> Result<Value, String> {
    let mut scope = Scope {
        vars: BTreeMap::new(),
        env: BTreeMap::new(),
        namespace: String::new(),
        file: path.to_path_buf(),
    };
    let mut out = Out {
        nodes: Vec::new(),
        declared: Vec::new(),
        args: Mapping::new(),
        depth: 0,
    };
    let mut given = overrides.clone();
    entities(launch_list(doc)?, &mut scope, &mut given, &mut out, true)?;
    if let Some((k, v)) = given.into_iter().next() {
        return Err(format!(
            "launch argument `{k}:={v}`: {} declares no such argument (it has: {})",
            path.display(),
            if out.declared.is_empty() {
                "none".into()
            } else {
                out.declared.join(", ")
            }
        ));
    }
    let mut top = Mapping::new();
    top.insert("args".into(), Value::Mapping(out.args));
    top.insert("nodes".into(), Value::Sequence(out.nodes));
    Ok(Value::Mapping(top))
}

/// The `arg` names a launch_ros YAML file declares (its own, not its includes').
pub fn declared_args(doc: &Value) -> Vec<String> {
    fn walk(list: &[Value], out: &mut Vec<String>) {
        for item in list {
            if let Some(name) = item
                .get("arg")
                .and_then(|a| a.get("name"))
                .and_then(Value::as_str)
            {
                out.push(name.to_string());
            }
            if let Some(children) = item.get("group").and_then(|g| g.get("children")) {
                walk(children.as_sequence().map_or(&[][..], Vec::as_slice), out);
            }
        }
    }
    let mut out = Vec::new();
    if let Ok(list) = launch_list(doc) {
        walk(list, &mut out);
    }
    out
}

fn launch_list(doc: &Value) -> Result<&Vec<Value>, String> {
    doc.get("launch")
        .and_then(Value::as_sequence)
        .ok_or_else(|| "`launch` must be a list of entities (`- node: {...}`)".to_string())
}

fn entities(
    list: &[Value],
    scope: &mut Scope,
    given: &mut BTreeMap<String, String>,
    out: &mut Out,
    top: bool,
) -> Result<(), String> {
    for item in list {
        let (kind, body) = match item.as_mapping() {
            Some(m) if m.len() == 1 => {
                let (k, v) = m.iter().next().expect("one entry");
                (k.as_str().unwrap_or_default().to_string(), v)
            }
            _ => {
                return Err(format!(
                    "an entity is a mapping with one key (its type), got {item:?}"
                ))
            }
        };
        let e = Entity::new(&kind, body)?;
        if !e.condition(scope)? {
            continue;
        }
        match kind.as_str() {
            "arg" => {
                let name = e.text("name")?;
                let default = e.opt_scalar("default")?;
                e.opt_scalar("description")?;
                e.done(&["if", "unless"])?;
                // An argument given by the includer or on the command line wins over the default.
                let value = match (top, given.remove(&name)) {
                    (_, Some(v)) => Some(v),
                    (false, None) => scope.vars.get(&name).cloned(),
                    (true, None) => None,
                }
                .or(default.map(|d| subst(&d, scope)).transpose()?);
                let Some(value) = value else {
                    return Err(format!(
                        "argument `{name}` has no default: pass `{name}:=VALUE`"
                    ));
                };
                if top {
                    out.declared.push(name.clone());
                    out.args.insert(name.clone().into(), value.clone().into());
                }
                scope.vars.insert(name, value);
            }
            "let" => {
                let name = e.text("name")?;
                let value = subst(&e.text("value")?, scope)?;
                e.done(&["if", "unless"])?;
                scope.vars.insert(name, value);
            }
            "set_env" => {
                let name = subst(&e.text("name")?, scope)?;
                let value = subst(&e.text("value")?, scope)?;
                e.done(&["if", "unless"])?;
                scope.env.insert(name, value);
            }
            "push-ros-namespace" | "push_ros_namespace" => {
                let ns = subst(&e.text("namespace")?, scope)?;
                e.done(&["if", "unless"])?;
                scope.namespace = join_namespace(&scope.namespace, &ns);
            }
            "group" => {
                let scoped = e.opt_bool("scoped")?.unwrap_or(true);
                let children = e.list("children")?;
                e.done(&["if", "unless", "forwarding"])?;
                // A group is part of its file: the command line's arguments reach its `arg`s.
                if scoped {
                    let mut inner = scope.clone();
                    entities(children, &mut inner, given, out, top)?;
                } else {
                    entities(children, scope, given, out, top)?;
                }
            }
            "include" => {
                let file = PathBuf::from(subst(&e.text("file")?, scope)?);
                let file = match file.is_absolute() {
                    true => file,
                    false => dir_of(&scope.file).join(file),
                };
                let mut inner = scope.clone();
                for a in e.opt_list("arg")? {
                    let a = Entity::new("arg", a)?;
                    let name = subst(&a.text("name")?, scope)?;
                    let value = subst(&a.text("value")?, scope)?;
                    a.done(&[])?;
                    inner.vars.insert(name, value);
                }
                e.done(&["if", "unless"])?;
                if out.depth >= 16 {
                    return Err(format!(
                        "include {}: nested 16 deep (a cycle?)",
                        file.display()
                    ));
                }
                let text = std::fs::read_to_string(&file)
                    .map_err(|err| format!("include {}: {err}", file.display()))?;
                let doc: Value = serde_yaml::from_str(&text)
                    .map_err(|err| format!("include {}: {err}", file.display()))?;
                if !is_ros_launch(&doc) {
                    return Err(format!(
                        "include {}: not a launch_ros YAML file (`launch:` at the top)",
                        file.display()
                    ));
                }
                inner.file = file;
                out.depth += 1;
                entities(
                    launch_list(&doc)?,
                    &mut inner,
                    &mut BTreeMap::new(),
                    out,
                    false,
                )?;
                out.depth -= 1;
            }
            "node" | "executable" => out.nodes.push(node(&kind, &e, scope)?),
            other => {
                return Err(format!(
                    "entity `{other}`: twinloop launch runs arg, let, set_env, node, executable, \
                     include, group and push-ros-namespace"
                ))
            }
        }
    }
    Ok(())
}

fn node(kind: &str, e: &Entity, scope: &Scope) -> Result<Value, String> {
    let mut n = Mapping::new();
    let mut set = |k: &str, v: Value| n.insert(k.into(), v);
    let program;
    if kind == "node" {
        let exec = subst(&e.text("exec")?, scope)?;
        let args = command_words(&e.opt_text("args")?.unwrap_or_default(), scope)?;
        match e.opt_text("pkg")?.map(|p| subst(&p, scope)).transpose()? {
            Some(p) if p == "twinloop" => {
                set("command", escaped(&exec));
                set("arguments", escaped_list(&args));
            }
            Some(p) => {
                return Err(format!(
                    "node `{exec}`: pkg `{p}`: twinloop launch runs twinloop's own nodes \
                     (pkg: twinloop); run other programs with `executable: {{cmd: ...}}`"
                ))
            }
            None => {
                set("exec", escaped_list(&[vec![exec.clone()], args].concat()));
            }
        };
        program = exec.clone();
        if let Some(ns) = e.opt_text("namespace")? {
            let ns = join_namespace(&scope.namespace, &subst(&ns, scope)?);
            set("namespace", escaped(&ns));
        } else if !scope.namespace.is_empty() {
            set("namespace", escaped(&scope.namespace));
        }
        let mut params = Mapping::new();
        let mut files = Vec::new();
        for p in e.opt_list("param")? {
            let p = Entity::new("param", p)?;
            match p.opt_text("from")? {
                Some(f) => {
                    p.done(&[])?;
                    files.push(subst(&f, scope)?);
                }
                None => param(&p, scope, &mut params)?,
            }
        }
        match files.as_slice() {
            [] => {}
            [f] => {
                let f = PathBuf::from(f);
                let f = match f.is_absolute() {
                    true => f,
                    false => dir_of(&scope.file).join(f),
                };
                set("params_file", escaped(&f.display().to_string()));
            }
            _ => {
                return Err(format!(
                    "node `{exec}`: one `param: [{{from: FILE}}]` at most"
                ))
            }
        }
        set("parameters", Value::Mapping(params));
        let mut remap = Mapping::new();
        for r in e.opt_list("remap")? {
            let r = Entity::new("remap", r)?;
            let from = subst(&r.text("from")?, scope)?;
            let to = subst(&r.text("to")?, scope)?;
            r.done(&[])?;
            remap.insert(escaped(&from), escaped(&to));
        }
        set("remap", Value::Mapping(remap));
    } else {
        let cmd = command_words(&e.text("cmd")?, scope)?;
        let Some(first) = cmd.first() else {
            return Err("executable: `cmd` is empty".into());
        };
        program = Path::new(first)
            .file_name()
            .map_or(first.clone(), |f| f.to_string_lossy().into_owned());
        set("exec", escaped_list(&cmd));
        set("ros_args", false.into());
    }
    let name = match e.opt_text("name")? {
        Some(n) => subst(&n, scope)?,
        None => program.replace(|c: char| !c.is_ascii_alphanumeric(), "_"),
    };
    set("name", escaped(&name));
    let mut env = Mapping::new();
    for (k, v) in &scope.env {
        env.insert(k.clone().into(), escaped(v));
    }
    for v in e.opt_list("env")? {
        let v = Entity::new("env", v)?;
        let k = subst(&v.text("name")?, scope)?;
        let value = subst(&v.text("value")?, scope)?;
        v.done(&[])?;
        env.insert(k.into(), escaped(&value));
    }
    set("env", Value::Mapping(env));
    let restart = match e
        .opt_scalar("respawn")?
        .map(|r| subst(&r, scope))
        .transpose()?
    {
        None => "never",
        Some(r) => match r.to_ascii_lowercase().as_str() {
            "true" | "1" => "always",
            "false" | "0" => "never",
            "on-failure" => "on-failure",
            _ => {
                return Err(format!(
                    "node `{name}`: respawn must be true, false or on-failure, got `{r}`"
                ))
            }
        },
    };
    set("restart", restart.into());
    let required = match e.opt_text("on_exit")? {
        None => false,
        Some(s) if s == "shutdown" => true,
        Some(s) => {
            return Err(format!(
                "node `{name}`: on_exit `{s}`: only `shutdown` is supported, as in launch"
            ))
        }
    };
    set("required", required.into());
    // twinloop launch prefixes every node's output with its name on the screen.
    e.opt_text("output")?;
    e.done(&["if", "unless"])
        .map_err(|err| format!("node `{name}`: {err}"))?;
    Ok(Value::Mapping(n))
}

/// A `param` entity (`name` with `value` or nested `param`s) into `params`, nested as mappings.
fn param(p: &Entity, scope: &Scope, params: &mut Mapping) -> Result<(), String> {
    let name = subst(&p.text("name")?, scope)?;
    let ty = p.opt_text("type")?;
    let value = p.opt("value");
    let nested = p.opt_list("param")?;
    p.done(&[])?;
    match (value, nested.is_empty()) {
        (Some(v), true) => {
            let v = param_value(v, ty.as_deref(), scope)
                .map_err(|e| format!("parameter `{name}`: {e}"))?;
            params.insert(name.into(), v);
        }
        (None, false) => {
            let mut inner = Mapping::new();
            for q in nested {
                param(&Entity::new("param", q)?, scope, &mut inner)?;
            }
            params.insert(name.into(), Value::Mapping(inner));
        }
        (Some(_), false) => {
            return Err(format!(
                "parameter `{name}`: `value` or nested `param`, not both"
            ))
        }
        (None, true) => {
            return Err(format!(
                "parameter `{name}` needs a `value` or nested `param`s"
            ))
        }
    }
    Ok(())
}

/// launch_ros's rule: a string with substitutions takes the YAML type of what it becomes
/// (unless `type: str`); a literal string stays a string; lists are taken element by element.
fn param_value(v: &Value, ty: Option<&str>, scope: &Scope) -> Result<Value, String> {
    Ok(match v {
        Value::String(s) if s.contains("$(") => {
            let text = subst(s, scope)?;
            match ty {
                Some("str") => escaped(&text),
                _ => match serde_yaml::from_str::<Value>(&text) {
                    Ok(v @ (Value::Bool(_) | Value::Number(_) | Value::Sequence(_))) => v,
                    _ => escaped(&text),
                },
            }
        }
        Value::String(s) => escaped(s),
        Value::Sequence(items) => Value::Sequence(
            items
                .iter()
                .map(|i| param_value(i, None, scope))
                .collect::<Result<_, _>>()?,
        ),
        Value::Bool(_) | Value::Number(_) => v.clone(),
        other => return Err(format!("a value is a scalar or a list, got {other:?}")),
    })
}

/// Keeps `$` literal through spec's own `${arg}` pass.
fn escaped(s: &str) -> Value {
    Value::String(s.replace('$', "$$"))
}

fn escaped_list(words: &[String]) -> Value {
    Value::Sequence(words.iter().map(|w| escaped(w)).collect())
}

fn dir_of(file: &Path) -> PathBuf {
    file.parent()
        .map(Path::to_path_buf)
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or_else(|| PathBuf::from("."))
}

fn join_namespace(outer: &str, ns: &str) -> String {
    let ns = ns.trim_end_matches('/');
    if ns.starts_with('/') || ns.is_empty() && outer.is_empty() {
        return ns.to_string();
    }
    let outer = outer.trim_end_matches('/');
    match (outer.is_empty(), ns.is_empty()) {
        (_, true) => outer.to_string(),
        (true, false) => format!("/{ns}"),
        (false, false) => format!("{outer}/{ns}"),
    }
}

/// Words as launch splits a command line: at whitespace outside quotes and outside `$(...)`
/// (a substitution's value stays within its word); `'...'` and `"..."` kept whole.
fn split_words(s: &str) -> Result<Vec<String>, String> {
    let (mut words, mut word, mut quote, mut any, mut depth) =
        (Vec::new(), String::new(), None, false, 0usize);
    let mut chars = s.chars().peekable();
    while let Some(c) = chars.next() {
        match (quote, c) {
            (None, '$') if chars.peek() == Some(&'(') => {
                depth += 1;
                word.push(c);
                any = true;
            }
            (None, ')') if depth > 0 => {
                depth -= 1;
                word.push(c);
            }
            (None, '\'' | '"') if depth == 0 => {
                quote = Some(c);
                any = true;
            }
            (Some(q), c) if c == q => quote = None,
            (None, c) if c.is_whitespace() && depth == 0 => {
                if any {
                    words.push(std::mem::take(&mut word));
                    any = false;
                }
            }
            (_, c) => {
                word.push(c);
                any = true;
            }
        }
    }
    if quote.is_some() {
        return Err(format!("unclosed quote in `{s}`"));
    }
    if any {
        words.push(word);
    }
    Ok(words)
}

/// A command line's words, each substituted.
fn command_words(s: &str, scope: &Scope) -> Result<Vec<String>, String> {
    split_words(s)?.iter().map(|w| subst(w, scope)).collect()
}

/// Evaluates the `$(...)` substitutions in `s`.
fn subst(s: &str, scope: &Scope) -> Result<String, String> {
    let mut out = String::new();
    let mut rest = s;
    while let Some(i) = rest.find("$(") {
        out.push_str(&rest[..i]);
        let (value, after) = one(&rest[i + 2..], scope).map_err(|e| format!("`{s}`: {e}"))?;
        out.push_str(&value);
        rest = after;
    }
    out.push_str(rest);
    Ok(out)
}

/// One substitution whose body starts `body` (after `$(`): its value and the text after `)`.
fn one<'a>(body: &'a str, scope: &Scope) -> Result<(String, &'a str), String> {
    // Arguments: words, where a nested `$(...)` or a quoted run is part of a word.
    let mut words: Vec<String> = Vec::new();
    let mut word: Option<String> = None;
    let mut rest = body;
    loop {
        let Some(c) = rest.chars().next() else {
            return Err("unclosed `$(`".into());
        };
        if c == ')' {
            rest = &rest[1..];
            break;
        }
        if rest.starts_with("$(") {
            let (v, after) = one(&rest[2..], scope)?;
            word.get_or_insert_with(String::new).push_str(&v);
            rest = after;
        } else if c == '\'' || c == '"' {
            let end = rest[1..].find(c).ok_or("unclosed quote")?;
            word.get_or_insert_with(String::new)
                .push_str(&rest[1..1 + end]);
            rest = &rest[end + 2..];
        } else if c.is_whitespace() {
            words.extend(word.take());
            rest = &rest[c.len_utf8()..];
        } else {
            word.get_or_insert_with(String::new).push(c);
            rest = &rest[c.len_utf8()..];
        }
    }
    words.extend(word);
    let Some((name, args)) = words.split_first() else {
        return Err("empty `$()`".into());
    };
    let truth = |w: &String| match w.to_ascii_lowercase().as_str() {
        "true" | "1" => Ok(true),
        "false" | "0" => Ok(false),
        _ => Err(format!("`$({name})`: `{w}` is not true or false")),
    };
    let b = |v: bool| v.to_string();
    let value = match (name.as_str(), args) {
        ("var", [v]) => scope.vars.get(v).cloned().ok_or_else(|| {
            let known: Vec<&str> = scope.vars.keys().map(String::as_str).collect();
            format!(
                "`$(var {v})`: no such launch argument (set: {})",
                known.join(", ")
            )
        })?,
        ("env", [v]) => std::env::var(v).map_err(|_| format!("`$(env {v})`: not set"))?,
        ("env", [v, default]) => std::env::var(v).unwrap_or_else(|_| default.clone()),
        ("dirname", []) => std::path::absolute(dir_of(&scope.file))
            .map_err(|e| e.to_string())?
            .display()
            .to_string(),
        ("filename", []) => std::path::absolute(&scope.file)
            .map_err(|e| e.to_string())?
            .display()
            .to_string(),
        ("find-pkg-share", [p]) if p == "twinloop" => package_share(&scope.file)?,
        ("find-pkg-share", [p]) => {
            return Err(format!(
                "`$(find-pkg-share {p})`: twinloop launch knows only twinloop"
            ))
        }
        ("not", [v]) => b(!truth(v)?),
        ("and", vs) if !vs.is_empty() => b(vs
            .iter()
            .map(truth)
            .collect::<Result<Vec<_>, _>>()?
            .iter()
            .all(|x| *x)),
        ("or", vs) if !vs.is_empty() => b(vs
            .iter()
            .map(truth)
            .collect::<Result<Vec<_>, _>>()?
            .iter()
            .any(|x| *x)),
        ("equals", [x, y]) => b(x == y),
        ("not-equals", [x, y]) => b(x != y),
        _ => {
            return Err(format!(
                "`$({})`: twinloop launch substitutes var, env, dirname, filename, \
                 find-pkg-share, not, and, or, equals, not-equals",
                words.join(" ")
            ))
        }
    };
    Ok((value, rest))
}

/// twinloop's share directory: the checkout (or install) holding the launch file, the first
/// directory above it with `assets/launch`.
fn package_share(file: &Path) -> Result<String, String> {
    let abs = std::path::absolute(file).map_err(|e| e.to_string())?;
    abs.ancestors()
        .find(|d| d.join("assets").join("launch").is_dir())
        .map(|d| d.display().to_string())
        .ok_or_else(|| {
            format!(
                "`$(find-pkg-share twinloop)`: no directory above {} holds assets/launch",
                file.display()
            )
        })
}

/// One entity's attributes, with the keys read so far (unknown keys are an error).
struct Entity<'a> {
    kind: String,
    map: &'a Mapping,
    read: std::cell::RefCell<Vec<String>>,
}

impl<'a> Entity<'a> {
    fn new(kind: &str, body: &'a Value) -> Result<Self, String> {
        let map = body
            .as_mapping()
            .ok_or_else(|| format!("`{kind}` needs attributes (a mapping), got {body:?}"))?;
        Ok(Entity {
            kind: kind.to_string(),
            map,
            read: Default::default(),
        })
    }
    fn opt(&self, key: &str) -> Option<&'a Value> {
        self.read.borrow_mut().push(key.to_string());
        self.map.get(key)
    }
    fn opt_scalar(&self, key: &str) -> Result<Option<String>, String> {
        match self.opt(key) {
            None | Some(Value::Null) => Ok(None),
            Some(Value::String(s)) => Ok(Some(s.clone())),
            Some(Value::Bool(b)) => Ok(Some(b.to_string())),
            Some(Value::Number(n)) => Ok(Some(n.to_string())),
            Some(v) => Err(format!(
                "`{}`: `{key}` must be a scalar, got {v:?}",
                self.kind
            )),
        }
    }
    fn opt_text(&self, key: &str) -> Result<Option<String>, String> {
        self.opt_scalar(key)
    }
    fn text(&self, key: &str) -> Result<String, String> {
        self.opt_text(key)?
            .ok_or_else(|| format!("`{}` needs `{key}`", self.kind))
    }
    fn opt_bool(&self, key: &str) -> Result<Option<bool>, String> {
        match self.opt(key) {
            None => Ok(None),
            Some(Value::Bool(b)) => Ok(Some(*b)),
            Some(v) => Err(format!(
                "`{}`: `{key}` must be true or false, got {v:?}",
                self.kind
            )),
        }
    }
    fn opt_list(&self, key: &str) -> Result<&'a [Value], String> {
        match self.opt(key) {
            None => Ok(&[]),
            Some(Value::Sequence(s)) => Ok(s),
            Some(v) => Err(format!(
                "`{}`: `{key}` must be a list, got {v:?}",
                self.kind
            )),
        }
    }
    fn list(&self, key: &str) -> Result<&'a [Value], String> {
        match self.map.get(key) {
            None => Err(format!("`{}` needs `{key}`", self.kind)),
            Some(_) => self.opt_list(key),
        }
    }
    /// `if` / `unless`, evaluated; false skips the entity.
    fn condition(&self, scope: &Scope) -> Result<bool, String> {
        let cond = |key: &str| -> Result<Option<bool>, String> {
            let Some(c) = self.opt_scalar(key)? else {
                return Ok(None);
            };
            match subst(&c, scope)?.trim().to_ascii_lowercase().as_str() {
                "true" | "1" => Ok(Some(true)),
                "false" | "0" => Ok(Some(false)),
                other => Err(format!(
                    "`{}`: `{key}: {c}` is `{other}`, not true or false",
                    self.kind
                )),
            }
        };
        match (cond("if")?, cond("unless")?) {
            (Some(_), Some(_)) => Err(format!("`{}`: `if` and `unless` together", self.kind)),
            (Some(c), None) => Ok(c),
            (None, Some(c)) => Ok(!c),
            (None, None) => Ok(true),
        }
    }
    /// Errs on any key not read (besides `also`).
    fn done(&self, also: &[&str]) -> Result<(), String> {
        let read = self.read.borrow();
        let unknown: Vec<String> = (self.map.keys())
            .filter_map(|k| k.as_str())
            .filter(|k| !read.iter().any(|r| r == k) && !also.contains(k))
            .map(str::to_string)
            .collect();
        match unknown.is_empty() {
            true => Ok(()),
            false => Err(format!(
                "`{}`: twinloop launch does not read {}",
                self.kind,
                unknown.join(", ")
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(text: &str, over: &[(&str, &str)]) -> Result<Value, String> {
        let doc: Value = serde_yaml::from_str(text).unwrap();
        assert!(is_ros_launch(&doc));
        let over = over
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        translate(&doc, Path::new("assets/launch/x.launch.yaml"), &over)
    }

    #[test]
    fn nodes_args_params_remaps_and_conditions() {
        let doc = run(
            r#"
launch:
  - arg: {name: hz, default: "15"}
  - arg: {name: record, default: "false"}
  - let: {name: ns, value: "/cell"}
  - node:
      pkg: twinloop
      exec: twin
      name: twin
      namespace: $(var ns)
      param:
        - {name: camera_hz, value: $(var hz)}
        - {name: split, value: "7"}
        - name: world
          param: [{name: grasp_assist, value: true}]
      remap: [{from: /tf, to: /twin/tf}]
      respawn: on-failure
      on_exit: shutdown
  - node: {pkg: twinloop, exec: bag, name: recorder, args: "record -o 'my bag' -a", if: $(var record)}
  - executable: {cmd: "echo hi", unless: $(not $(equals $(var hz) 15))}
"#,
            &[],
        )
        .unwrap();
        let nodes = doc["nodes"].as_sequence().unwrap();
        assert_eq!(nodes.len(), 2, "{nodes:?}");
        let twin = &nodes[0];
        assert_eq!(twin["command"], "twin");
        assert_eq!(twin["namespace"], "/cell");
        assert_eq!(twin["parameters"]["camera_hz"], 15);
        // A literal string stays a string, as launch_ros keeps it.
        assert_eq!(twin["parameters"]["split"], "7");
        assert_eq!(twin["parameters"]["world"]["grasp_assist"], true);
        assert_eq!(twin["remap"]["/tf"], "/twin/tf");
        assert_eq!(twin["restart"], "on-failure");
        assert_eq!(twin["required"], true);
        assert_eq!(nodes[1]["exec"][0], "echo");
        assert_eq!(nodes[1]["name"], "echo");
        assert_eq!(doc["args"]["hz"], "15");

        let doc = run(
            r#"
launch:
  - arg: {name: record, default: "false"}
  - node: {pkg: twinloop, exec: bag, name: recorder, args: "record -o 'my bag' -a", if: $(var record)}
"#,
            &[("record", "true")],
        )
        .unwrap();
        let rec = &doc["nodes"][0];
        assert_eq!(rec["command"], "bag");
        assert_eq!(rec["arguments"][2], "my bag");
    }

    #[test]
    fn refusals_name_what_is_wrong() {
        let bad = |text: &str| run(text, &[]).unwrap_err();
        assert!(
            bad("launch:\n  - node: {pkg: twinloop, exec: twin, color: red}\n").contains("color")
        );
        assert!(
            bad("launch:\n  - node: {pkg: demo_nodes_cpp, exec: talker}\n")
                .contains("pkg: twinloop")
        );
        assert!(bad("launch:\n  - timer: {period: 1}\n").contains("timer"));
        assert!(
            bad("launch:\n  - node: {pkg: twinloop, exec: $(eval 1), name: a}\n").contains("eval")
        );
        assert!(bad("launch:\n  - arg: {name: x}\n").contains("x:=VALUE"));
        let doc: Value = serde_yaml::from_str("launch:\n  - arg: {name: x, default: a}\n").unwrap();
        let over = BTreeMap::from([("y".to_string(), "1".to_string())]);
        let e = translate(&doc, Path::new("f.yaml"), &over).err().unwrap();
        assert!(e.contains("`y:=1`") && e.contains("it has: x"), "{e}");
    }

    #[test]
    fn groups_scope_lets_and_push_namespaces() {
        let doc = run(
            r#"
launch:
  - let: {name: n, value: outer}
  - group:
      children:
        - push-ros-namespace: {namespace: robot}
        - let: {name: n, value: inner}
        - node: {pkg: twinloop, exec: fusion, name: $(var n)}
  - node: {pkg: twinloop, exec: policy, name: $(var n)}
"#,
            &[],
        )
        .unwrap();
        assert_eq!(doc["nodes"][0]["name"], "inner");
        assert_eq!(doc["nodes"][0]["namespace"], "/robot");
        assert_eq!(doc["nodes"][1]["name"], "outer");
        assert!(doc["nodes"][1].get("namespace").is_none());
        assert_eq!(join_namespace("/a", "b"), "/a/b");
        assert_eq!(join_namespace("/a", "/b"), "/b");
    }

    #[test]
    fn words_split_as_a_shell_does() {
        assert_eq!(
            split_words(r#"a 'b c' "d" e"#).unwrap(),
            ["a", "b c", "d", "e"]
        );
        assert_eq!(split_words("  ").unwrap(), Vec::<String>::new());
        assert_eq!(
            split_words("-o $(var a b) x").unwrap(),
            ["-o", "$(var a b)", "x"]
        );
        assert!(split_words("'open").is_err());
    }
}
