//! Speed x load tables.

use super::*;
