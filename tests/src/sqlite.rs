//! A SQLite file opened with sqlx, for tests that read or write the database as an operator or
//! an older server would.

use std::path::Path;

/// A SQLite file opened with sqlx (one connection: `ATTACH` holds for every query), with a
/// runtime to run the queries on: the database as an older server, or an operator, left it.
pub struct Sqlite {
    runtime: tokio::runtime::Runtime,
    pool: sqlx::SqlitePool,
}

impl Sqlite {
    /// Opens (creating) `path`; with `up_to`, applies the migrations of `migrations/` up to that
    /// version first.
    pub fn open(path: &Path, up_to: Option<i64>) -> Sqlite {
        use std::str::FromStr;
        let runtime = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .unwrap();
        let pool = runtime.block_on(async {
            let url = format!("sqlite://{}", path.display());
            let options = sqlx::sqlite::SqliteConnectOptions::from_str(&url)
                .unwrap()
                .create_if_missing(true)
                .foreign_keys(true);
            let pool = sqlx::sqlite::SqlitePoolOptions::new()
                .max_connections(1)
                .connect_with(options)
                .await
                .unwrap();
            if let Some(last) = up_to {
                let all = sqlx::migrate!("../migrations");
                let before = sqlx::migrate::Migrator {
                    migrations: std::borrow::Cow::Owned(
                        all.iter().filter(|m| m.version <= last).cloned().collect(),
                    ),
                    ..sqlx::migrate::Migrator::DEFAULT
                };
                assert_eq!(before.iter().count() as i64, last, "migrations 1..={last}");
                before.run(&pool).await.unwrap();
            }
            pool
        });
        Sqlite { runtime, pool }
    }

    /// Runs a statement; the rows it changed.
    pub fn exec(&self, sql: &str) -> u64 {
        self.runtime
            .block_on(sqlx::query(sqlx::AssertSqlSafe(sql)).execute(&self.pool))
            .unwrap_or_else(|e| panic!("{sql}: {e}"))
            .rows_affected()
    }

    /// The rows of a query, as tuples.
    pub fn rows<T>(&self, sql: &str) -> Vec<T>
    where
        T: for<'r> sqlx::FromRow<'r, sqlx::sqlite::SqliteRow> + Send + Unpin,
    {
        self.runtime
            .block_on(sqlx::query_as(sqlx::AssertSqlSafe(sql)).fetch_all(&self.pool))
            .unwrap_or_else(|e| panic!("{sql}: {e}"))
    }

    pub fn close(self) {
        self.runtime.block_on(self.pool.close());
    }
}
