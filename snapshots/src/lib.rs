//! Rendered snapshots of SVME Lab's views: see `tests/views.rs`. The test renders with
//! wgpu (a software Vulkan, lavapipe, on a machine without a GPU) and compares the
//! pictures with `tests/snapshots/*.png` at the repository's root; this crate has no code
//! of its own. It is a workspace member outside `default-members`, so that the root's
//! `cargo build|test|clippy` never compile wgpu.
