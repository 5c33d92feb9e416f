//! A minimal element tree over quick-xml: names, attributes, children. Names
//! and attribute values are slices of the parsed text where they can be (all
//! names; values without entities), and the whole tree is two arrays (the
//! elements in document order, linked to their first child and next
//! sibling, and every attribute, each element's consecutive), so that a model
//! description of a few thousand variables is neither a few hundred thousand
//! small allocations nor as many frees.

use std::borrow::Cow;

use quick_xml::XmlVersion;
use quick_xml::events::{BytesStart, Event};
use quick_xml::reader::Reader;

/// No element (a link's end).
const NONE: u32 = u32::MAX;

/// One parsed XML text that lives `'a`: its elements and their attributes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Document<'a> {
    nodes: Vec<Node<'a>>,
    attributes: Vec<(Cow<'a, str>, Cow<'a, str>)>,
    root: u32,
}

#[derive(Clone, Debug, PartialEq)]
struct Node<'a> {
    name: Cow<'a, str>,
    /// `attributes[attrs.0..attrs.1]`.
    attrs: (u32, u32),
    first_child: u32,
    last_child: u32,
    next_sibling: u32,
    line: u32,
}

impl<'a> Document<'a> {
    /// The root element.
    pub fn root(&self) -> Element<'_, 'a> {
        Element {
            doc: self,
            index: self.root,
        }
    }
}

/// One element of a [`Document`] (a handle: copy it freely).
#[derive(Clone, Copy, Debug)]
pub struct Element<'d, 'a> {
    doc: &'d Document<'a>,
    index: u32,
}

impl PartialEq for Element<'_, '_> {
    fn eq(&self, other: &Self) -> bool {
        std::ptr::eq(self.doc, other.doc) && self.index == other.index
    }
}

/// The children of an element, in document order.
#[derive(Clone)]
pub struct Children<'d, 'a> {
    doc: &'d Document<'a>,
    next: u32,
}

impl<'d, 'a> Iterator for Children<'d, 'a> {
    type Item = Element<'d, 'a>;
    fn next(&mut self) -> Option<Element<'d, 'a>> {
        (self.next != NONE).then(|| {
            let e = Element {
                doc: self.doc,
                index: self.next,
            };
            self.next = self.doc.nodes[self.next as usize].next_sibling;
            e
        })
    }
}

impl<'d, 'a> Element<'d, 'a> {
    fn node(self) -> &'d Node<'a> {
        &self.doc.nodes[self.index as usize]
    }

    /// The element's name.
    pub fn name(self) -> &'d str {
        &self.node().name
    }

    /// 1-based line of the start tag.
    pub fn line(self) -> usize {
        self.node().line as usize
    }

    /// Attributes in document order (values with entities replaced).
    pub fn attributes(self) -> &'d [(Cow<'a, str>, Cow<'a, str>)] {
        let (from, to) = self.node().attrs;
        &self.doc.attributes[from as usize..to as usize]
    }

    /// An attribute's value.
    pub fn attr(self, name: &str) -> Option<&'d str> {
        self.attributes()
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_ref())
    }

    /// The name without its namespace prefix (`ssd:System` → `System`).
    pub fn local_name(self) -> &'d str {
        let name = self.name();
        name.rsplit(':').next().unwrap_or(name)
    }

    /// Child elements in document order.
    pub fn children(self) -> Children<'d, 'a> {
        Children {
            doc: self.doc,
            next: self.node().first_child,
        }
    }

    /// The first child whose local name is `name`, whatever its prefix.
    pub fn child_local(self, name: &str) -> Option<Element<'d, 'a>> {
        self.children().find(|c| c.local_name() == name)
    }

    /// All children whose local name is `name`.
    pub fn children_local<'s>(
        self,
        name: &'s str,
    ) -> impl Iterator<Item = Element<'d, 'a>> + use<'d, 'a, 's> {
        self.children().filter(move |c| c.local_name() == name)
    }

    /// All descendants (depth first) whose local name is `name`.
    pub fn descendants_local(self, name: &str) -> Vec<Element<'d, 'a>> {
        let mut out = Vec::new();
        for c in self.children() {
            if c.local_name() == name {
                out.push(c);
            }
            out.extend(c.descendants_local(name));
        }
        out
    }

    /// The first child named `name`.
    pub fn child(self, name: &str) -> Option<Element<'d, 'a>> {
        self.children().find(|c| c.name() == name)
    }

    /// All children named `name`.
    pub fn children_named<'s>(
        self,
        name: &'s str,
    ) -> impl Iterator<Item = Element<'d, 'a>> + use<'d, 'a, 's> {
        self.children().filter(move |c| c.name() == name)
    }
}

/// Line numbers of byte positions, for positions met in increasing order:
/// counts only the newlines since the last position (linear in the text).
struct Lines<'a> {
    text: &'a [u8],
    pos: usize,
    line: usize,
}

impl<'a> Lines<'a> {
    fn new(text: &'a str) -> Lines<'a> {
        Lines {
            text: text.as_bytes(),
            pos: 0,
            line: 1,
        }
    }

    /// The 1-based line of byte `byte`.
    fn at(&mut self, byte: usize) -> usize {
        let byte = byte.min(self.text.len());
        if byte < self.pos {
            // Not met in order: count from the start.
            return self.text[..byte].iter().filter(|b| **b == b'\n').count() + 1;
        }
        self.line += self.text[self.pos..byte]
            .iter()
            .filter(|b| **b == b'\n')
            .count();
        self.pos = byte;
        self.line
    }
}

/// `part` as the slice of `text` it is, when it is one (quick-xml reading a
/// `&str` hands out slices of it), else a copy (a value whose entities were
/// replaced).
fn from_text<'a>(text: &'a str, part: &[u8]) -> Result<Cow<'a, str>, std::str::Utf8Error> {
    let start = (part.as_ptr() as usize).wrapping_sub(text.as_ptr() as usize);
    match start
        .checked_add(part.len())
        .and_then(|end| text.get(start..end))
    {
        Some(s) if s.as_ptr() == part.as_ptr() => Ok(Cow::Borrowed(s)),
        _ => std::str::from_utf8(part).map(|s| Cow::Owned(s.to_owned())),
    }
}

/// Appends the element of start tag `e` (at `line`) to `doc`, its
/// attributes to `doc.attributes`, and links it as the last child of
/// `parent` (or makes it the root); returns its index.
fn element<'a>(
    doc: &mut Document<'a>,
    text: &'a str,
    line: usize,
    e: &BytesStart<'_>,
    parent: Option<u32>,
) -> Result<u32, String> {
    let utf8 = |err: std::str::Utf8Error| format!("line {line}: {err}");
    let name = from_text(text, e.name().into_inner().as_bytes()).map_err(utf8)?;
    let first = doc.attributes.len();
    // quick-xml's own check for repeated names keeps a vector per element;
    // the names are compared here instead, once the element's few are read.
    for a in e.attributes().with_checks(false) {
        let a = a.map_err(|err| format!("line {line}: bad attribute in <{name}>: {err}"))?;
        let key = from_text(text, a.key.into_inner().as_bytes()).map_err(utf8)?;
        let value = match a
            .normalized_value(XmlVersion::Implicit1_0)
            .map_err(|err| format!("line {line}: bad value of {name}/@{key}: {err}"))?
        {
            Cow::Borrowed(v) => from_text(text, v.as_bytes()).map_err(utf8)?,
            Cow::Owned(v) => Cow::Owned(v),
        };
        doc.attributes.push((key, value));
    }
    let attrs = &doc.attributes[first..];
    for (i, (key, _)) in attrs.iter().enumerate() {
        if attrs[..i].iter().any(|(k, _)| k == key) {
            return Err(format!(
                "line {line}: bad attribute in <{name}>: {key} is given twice"
            ));
        }
    }
    let too_many = || format!("line {line}: more than {NONE} elements or attributes");
    let index = u32::try_from(doc.nodes.len())
        .ok()
        .filter(|i| *i != NONE)
        .ok_or_else(too_many)?;
    let attrs = (
        u32::try_from(first).map_err(|_| too_many())?,
        u32::try_from(doc.attributes.len()).map_err(|_| too_many())?,
    );
    doc.nodes.push(Node {
        name,
        attrs,
        first_child: NONE,
        last_child: NONE,
        next_sibling: NONE,
        line: u32::try_from(line).unwrap_or(u32::MAX),
    });
    match parent {
        Some(p) => {
            let last = doc.nodes[p as usize].last_child;
            if last == NONE {
                doc.nodes[p as usize].first_child = index;
            } else {
                doc.nodes[last as usize].next_sibling = index;
            }
            doc.nodes[p as usize].last_child = index;
        }
        None => doc.root = index,
    }
    Ok(index)
}

/// How deep elements may nest: a model description nests 5 levels, an SSD
/// about 10; far deeper is a hostile file, refused before the tree's
/// recursive walks could overflow the stack.
pub const MAX_DEPTH: usize = 256;

/// Parses `text` into its elements (the root: [`Document::root`]). Refused
/// with the line: a document type declaration (FMI and SSP files have none;
/// its entities could expand without bound), elements nested deeper than
/// [`MAX_DEPTH`], an entity other than XML's five and character references.
pub fn parse(text: &str) -> Result<Document<'_>, String> {
    let mut reader = Reader::from_str(text);
    let mut lines = Lines::new(text);
    // About one element per 40 bytes and five attributes per element in a
    // model description: reserved once rather than grown (up to a few MB; a
    // larger text grows them).
    let mut doc = Document {
        nodes: Vec::with_capacity((text.len() / 40).min(1 << 16)),
        attributes: Vec::with_capacity((text.len() / 8).min(1 << 18)),
        root: NONE,
    };
    let mut stack: Vec<u32> = Vec::new();
    loop {
        let pos = reader.buffer_position() as usize;
        let event = reader
            .read_event()
            .map_err(|e| format!("line {}: XML error: {e}", lines.at(pos)))?;
        match event {
            Event::Start(e) => {
                if stack.len() >= MAX_DEPTH {
                    return Err(format!(
                        "line {}: elements nested deeper than {MAX_DEPTH} levels",
                        lines.at(pos)
                    ));
                }
                let i = element(&mut doc, text, lines.at(pos), &e, stack.last().copied())?;
                stack.push(i);
            }
            Event::DocType(_) => {
                return Err(format!(
                    "line {}: a document type declaration (<!DOCTYPE>) is not accepted: \
                     FMI and SSP files have none, and its entities could expand without bound",
                    lines.at(pos)
                ));
            }
            Event::Empty(e) => {
                element(&mut doc, text, lines.at(pos), &e, stack.last().copied())?;
            }
            Event::End(_) => {
                stack.pop().ok_or("unbalanced end tag")?;
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if let Some(open) = stack.last() {
        return Err(format!(
            "unclosed element <{}>",
            doc.nodes[*open as usize].name
        ));
    }
    if doc.root == NONE {
        return Err("no root element".to_owned());
    }
    Ok(doc)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_repeated_attribute_is_refused_with_its_name_and_line() {
        let e = parse("<a>\n  <b x=\"1\" y=\"2\" x=\"3\"/>\n</a>").unwrap_err();
        assert_eq!(e, "line 2: bad attribute in <b>: x is given twice");
        // The same name on two elements is no repetition.
        assert!(parse("<a x=\"1\"><b x=\"2\"/></a>").is_ok());
    }

    #[test]
    fn tree_attributes_and_lines() {
        let doc = parse("<a x=\"1 &amp; 2\">\n  <b/>\n  <c><d y='z'/></c>\n</a>").unwrap();
        let root = doc.root();
        assert_eq!(root.name(), "a");
        assert_eq!(root.attr("x"), Some("1 & 2"));
        assert_eq!(root.children().count(), 2);
        assert_eq!(root.child("b").unwrap().line(), 2);
        assert_eq!(
            root.child("c").unwrap().child("d").unwrap().attr("y"),
            Some("z")
        );
    }

    #[test]
    fn names_and_plain_values_are_slices_of_the_text() {
        let doc = parse("<a x=\"plain\" y=\"1 &lt; 2\"><b z='q'/></a>").unwrap();
        let root = doc.root();
        assert!(matches!(doc.nodes[0].name, Cow::Borrowed("a")));
        let (k, v) = &root.attributes()[0];
        assert!(matches!(
            (k, v),
            (Cow::Borrowed("x"), Cow::Borrowed("plain"))
        ));
        // An entity is replaced, so that value is a copy.
        assert!(matches!(&root.attributes()[1].1, Cow::Owned(s) if s == "1 < 2"));
        let b = root.child("b").unwrap();
        assert!(matches!(b.attributes()[0].1, Cow::Borrowed("q")));
    }

    #[test]
    fn malformed_is_an_error() {
        assert!(parse("<a><b></a>").is_err());
        assert!(parse("").is_err());
    }

    #[test]
    fn hostile_xml_is_refused_with_its_line() {
        // Nesting past the limit (a million levels would overflow the
        // recursive walks' stack), refused at the first level too many.
        let deep = format!(
            "<a>\n{}{}",
            "<b>".repeat(MAX_DEPTH),
            "</b>".repeat(MAX_DEPTH)
        );
        assert_eq!(
            parse(&deep).unwrap_err(),
            format!("line 2: elements nested deeper than {MAX_DEPTH} levels")
        );
        let ok = format!("{}{}", "<b>".repeat(MAX_DEPTH), "</b>".repeat(MAX_DEPTH));
        assert!(parse(&ok).is_ok());
        // The billion laughs: refused at its declaration.
        let laughs = "<?xml version=\"1.0\"?>\n<!DOCTYPE lolz [<!ENTITY lol \"lol\">\n\
                      <!ENTITY lol2 \"&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;\">]>\n\
                      <a x=\"&lol2;\"/>";
        let e = parse(laughs).unwrap_err();
        assert!(e.starts_with("line 2: a document type declaration"), "{e}");
        // An entity no declaration defines, in a value: refused, not expanded.
        let e = parse("<a>\n<b x=\"&lol;\"/></a>").unwrap_err();
        assert!(e.starts_with("line 2:") && e.contains("lol"), "{e}");
    }
}
