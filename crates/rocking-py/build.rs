//! On macOS an extension module's Python symbols must be allowed to stay undefined at
//! link time (`-undefined dynamic_lookup`); elsewhere this does nothing.

fn main() {
    pyo3_build_config::add_extension_module_link_args();
}
