//! The one form every exported C function takes: a line of an export table names the C
//! function, its arguments as the standard writes them, and the generic function that
//! implements it, which is called with the model type and the C function's name.

/// Expands an export table (see `export_fmi2!` and `export_fmi3!`): each line
/// `cName(arg: Type, ...) -> Ret = path::to::generic;` becomes
/// `#[no_mangle] pub unsafe extern "C" fn cName(arg: Type, ...) -> Ret`, which calls
/// `$crate::path::to::generic::<Model>(arg, ..., "cName")`.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi_export_table {
    ($model:ty; $($name:ident($($a:ident: $t:ty),*) $(-> $r:ty)? = $($f:ident)::+;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name($($a: $t),*) $(-> $r)? {
                // SAFETY: the importer keeps the standard's contract for the arguments,
                // which is the contract of the generic function.
                unsafe { $crate::$($f)::+::<$model>($($a,)* stringify!($name)) }
            }
        )*
    };
}

/// Expands a table of the C functions a model does not offer: each line
/// `cName(c: Instance, arg: Type, ...) => StateTableRow, "reason";` becomes a
/// `#[no_mangle]` function that checks the call against the state table's row and refuses
/// it with an error that names the function and the reason.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi_refused_table {
    ($model:ty; $($name:ident($c:ident: $ct:ty $(, $a:ident: $t:ty)*) => $func:ident, $why:literal;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name($c: $ct $(, $a: $t)*) -> i32 {
                $(let _ = $a;)*
                let func = $crate::fmi::state::Func::$func;
                // SAFETY: `c` is NULL or a live instance, as the standard requires.
                unsafe { $crate::fmi::ffi::refuse::<$model>($c, func, stringify!($name), $why) }
            }
        )*
    };
}
