//! `raytree api-key`: a new API key and its line for the keys file.

use super::CliError;

#[derive(clap::Args)]
pub struct ApiKeyArgs {
    /// The key's name: its jobs are its own.
    pub name: String,
}

impl ApiKeyArgs {
    pub fn run(self) -> Result<(), CliError> {
        api_key_command(&self.name)
    }
}

/// `raytree api-key NAME`: a new key, and the line of the keys file that accepts it.
pub fn api_key_command(name: &str) -> Result<(), CliError> {
    if name.is_empty() || name.chars().any(char::is_whitespace) {
        return Err(CliError::Usage(
            "the key's name must be one word (no spaces)".into(),
        ));
    }
    let key = crate::server::new_key();
    super::output::print(format_args!(
        "key: {key}\nline for the --api-keys file: {name} {}\n",
        crate::server::hash_hex(&key)
    ))
}
