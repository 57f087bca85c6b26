// Generated from the fmi-sys 0.6 bindings (all 75 FMI 3.0 functions). Every signature is checked at
// compile time against the fmi-sys function-pointer type; Booleans passed by value are declared `u8`
// (read as bytes, any non-zero is true: a byte other than 0/1 in a Rust `bool` is undefined
// behaviour), checked against fmi-sys with `u8` in place of `fmi3Boolean` at exactly those positions.

/// Exports all 75 `fmi3*` C symbols for the model type `$m` (implementing [`crate::Slave`]).
#[macro_export]
macro_rules! export_fmi3 {
    ($m:ty) => {
        #[allow(non_snake_case, unused_variables, clippy::missing_safety_doc)]
        pub mod fmi3_exports {
            use super::*;
            use $crate::sys::*;
            static FMI_VERSION: &[u8] = b"3.0\0";
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVersion() -> *const ::std::os::raw::c_char {
                FMI_VERSION.as_ptr() as *const ::std::os::raw::c_char
            }
            const _: fmi3GetVersionTYPE = Some(fmi3GetVersion);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                instance: fmi3Instance,
                loggingOn: u8,
                nCategories: usize,
                categories: *const fmi3String,
            ) -> fmi3Status {
                $crate::api::set_debug_logging::<$m>(instance, loggingOn, nCategories, categories)
            }
            // Booleans by value are read as bytes (any non-zero is true): the signature is
            // fmi-sys's with `u8` in place of `fmi3Boolean` at exactly those positions.
            const _: fmi3SetDebugLoggingTYPE = Some(unsafe {
                ::std::mem::transmute::<
                    unsafe extern "C" fn(fmi3Instance, u8, usize, *const fmi3String) -> fmi3Status,
                    unsafe extern "C" fn(
                        fmi3Instance,
                        fmi3Boolean,
                        usize,
                        *const fmi3String,
                    ) -> fmi3Status,
                >(fmi3SetDebugLogging)
            });
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                resourcePath: fmi3String,
                visible: u8,
                loggingOn: u8,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                $crate::api::unsupported_instantiate::<$m>(
                    instanceEnvironment,
                    logMessage,
                    "fmi3InstantiateModelExchange",
                )
            }
            // Booleans by value are read as bytes (any non-zero is true): the signature is
            // fmi-sys's with `u8` in place of `fmi3Boolean` at exactly those positions.
            const _: fmi3InstantiateModelExchangeTYPE = Some(unsafe {
                ::std::mem::transmute::<
                    unsafe extern "C" fn(
                        fmi3String,
                        fmi3String,
                        fmi3String,
                        u8,
                        u8,
                        fmi3InstanceEnvironment,
                        fmi3LogMessageCallback,
                    ) -> fmi3Instance,
                    unsafe extern "C" fn(
                        fmi3String,
                        fmi3String,
                        fmi3String,
                        fmi3Boolean,
                        fmi3Boolean,
                        fmi3InstanceEnvironment,
                        fmi3LogMessageCallback,
                    ) -> fmi3Instance,
                >(fmi3InstantiateModelExchange)
            });
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                resourcePath: fmi3String,
                visible: u8,
                loggingOn: u8,
                eventModeUsed: u8,
                earlyReturnAllowed: u8,
                requiredIntermediateVariables: *const fmi3ValueReference,
                nRequiredIntermediateVariables: usize,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback,
                intermediateUpdate: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                $crate::api::instantiate::<$m>(
                    instanceName,
                    instantiationToken,
                    loggingOn,
                    eventModeUsed,
                    instanceEnvironment,
                    logMessage,
                )
            }
            // Booleans by value are read as bytes (any non-zero is true): the signature is
            // fmi-sys's with `u8` in place of `fmi3Boolean` at exactly those positions.
            const _: fmi3InstantiateCoSimulationTYPE = Some(unsafe {
                ::std::mem::transmute::<
                    unsafe extern "C" fn(
                        fmi3String,
                        fmi3String,
                        fmi3String,
                        u8,
                        u8,
                        u8,
                        u8,
                        *const fmi3ValueReference,
                        usize,
                        fmi3InstanceEnvironment,
                        fmi3LogMessageCallback,
                        fmi3IntermediateUpdateCallback,
                    ) -> fmi3Instance,
                    unsafe extern "C" fn(
                        fmi3String,
                        fmi3String,
                        fmi3String,
                        fmi3Boolean,
                        fmi3Boolean,
                        fmi3Boolean,
                        fmi3Boolean,
                        *const fmi3ValueReference,
                        usize,
                        fmi3InstanceEnvironment,
                        fmi3LogMessageCallback,
                        fmi3IntermediateUpdateCallback,
                    ) -> fmi3Instance,
                >(fmi3InstantiateCoSimulation)
            });
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                resourcePath: fmi3String,
                visible: u8,
                loggingOn: u8,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback,
                clockUpdate: fmi3ClockUpdateCallback,
                lockPreemption: fmi3LockPreemptionCallback,
                unlockPreemption: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                $crate::api::unsupported_instantiate::<$m>(
                    instanceEnvironment,
                    logMessage,
                    "fmi3InstantiateScheduledExecution",
                )
            }
            // Booleans by value are read as bytes (any non-zero is true): the signature is
            // fmi-sys's with `u8` in place of `fmi3Boolean` at exactly those positions.
            const _: fmi3InstantiateScheduledExecutionTYPE = Some(unsafe {
                ::std::mem::transmute::<
                    unsafe extern "C" fn(
                        fmi3String,
                        fmi3String,
                        fmi3String,
                        u8,
                        u8,
                        fmi3InstanceEnvironment,
                        fmi3LogMessageCallback,
                        fmi3ClockUpdateCallback,
                        fmi3LockPreemptionCallback,
                        fmi3UnlockPreemptionCallback,
                    ) -> fmi3Instance,
                    unsafe extern "C" fn(
                        fmi3String,
                        fmi3String,
                        fmi3String,
                        fmi3Boolean,
                        fmi3Boolean,
                        fmi3InstanceEnvironment,
                        fmi3LogMessageCallback,
                        fmi3ClockUpdateCallback,
                        fmi3LockPreemptionCallback,
                        fmi3UnlockPreemptionCallback,
                    ) -> fmi3Instance,
                >(fmi3InstantiateScheduledExecution)
            });
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
                $crate::api::free_instance::<$m>(instance)
            }
            const _: fmi3FreeInstanceTYPE = Some(fmi3FreeInstance);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                instance: fmi3Instance,
                toleranceDefined: u8,
                tolerance: fmi3Float64,
                startTime: fmi3Float64,
                stopTimeDefined: u8,
                stopTime: fmi3Float64,
            ) -> fmi3Status {
                $crate::api::enter_initialization::<$m>(
                    instance,
                    startTime,
                    stopTimeDefined,
                    stopTime,
                )
            }
            // Booleans by value are read as bytes (any non-zero is true): the signature is
            // fmi-sys's with `u8` in place of `fmi3Boolean` at exactly those positions.
            const _: fmi3EnterInitializationModeTYPE = Some(unsafe {
                ::std::mem::transmute::<
                    unsafe extern "C" fn(
                        fmi3Instance,
                        u8,
                        fmi3Float64,
                        fmi3Float64,
                        u8,
                        fmi3Float64,
                    ) -> fmi3Status,
                    unsafe extern "C" fn(
                        fmi3Instance,
                        fmi3Boolean,
                        fmi3Float64,
                        fmi3Float64,
                        fmi3Boolean,
                        fmi3Float64,
                    ) -> fmi3Status,
                >(fmi3EnterInitializationMode)
            });
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                $crate::api::exit_initialization::<$m>(instance)
            }
            const _: fmi3ExitInitializationModeTYPE = Some(fmi3ExitInitializationMode);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3EnterEventMode")
            }
            const _: fmi3EnterEventModeTYPE = Some(fmi3EnterEventMode);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
                $crate::api::terminate::<$m>(instance)
            }
            const _: fmi3TerminateTYPE = Some(fmi3Terminate);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
                $crate::api::reset::<$m>(instance)
            }
            const _: fmi3ResetTYPE = Some(fmi3Reset);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat32(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut fmi3Float32,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetFloat32")
            }
            const _: fmi3GetFloat32TYPE = Some(fmi3GetFloat32);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut fmi3Float64,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::get_float64::<$m>(
                    instance,
                    valueReferences,
                    nValueReferences,
                    values,
                    nValues,
                )
            }
            const _: fmi3GetFloat64TYPE = Some(fmi3GetFloat64);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt8(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut fmi3Int8,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetInt8")
            }
            const _: fmi3GetInt8TYPE = Some(fmi3GetInt8);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt8(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut fmi3UInt8,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetUInt8")
            }
            const _: fmi3GetUInt8TYPE = Some(fmi3GetUInt8);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt16(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut fmi3Int16,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetInt16")
            }
            const _: fmi3GetInt16TYPE = Some(fmi3GetInt16);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt16(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut fmi3UInt16,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetUInt16")
            }
            const _: fmi3GetUInt16TYPE = Some(fmi3GetUInt16);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut fmi3Int32,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::get_int32::<$m>(
                    instance,
                    valueReferences,
                    nValueReferences,
                    values,
                    nValues,
                )
            }
            const _: fmi3GetInt32TYPE = Some(fmi3GetInt32);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt32(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut fmi3UInt32,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetUInt32")
            }
            const _: fmi3GetUInt32TYPE = Some(fmi3GetUInt32);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt64(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut fmi3Int64,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::get_int64::<$m>(
                    instance,
                    valueReferences,
                    nValueReferences,
                    values,
                    nValues,
                )
            }
            const _: fmi3GetInt64TYPE = Some(fmi3GetInt64);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt64(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut fmi3UInt64,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetUInt64")
            }
            const _: fmi3GetUInt64TYPE = Some(fmi3GetUInt64);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut fmi3Boolean,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::get_boolean::<$m>(
                    instance,
                    valueReferences,
                    nValueReferences,
                    values,
                    nValues,
                )
            }
            const _: fmi3GetBooleanTYPE = Some(fmi3GetBoolean);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut fmi3String,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetString")
            }
            const _: fmi3GetStringTYPE = Some(fmi3GetString);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                valueSizes: *mut usize,
                values: *mut fmi3Binary,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetBinary")
            }
            const _: fmi3GetBinaryTYPE = Some(fmi3GetBinary);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut fmi3Clock,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetClock")
            }
            const _: fmi3GetClockTYPE = Some(fmi3GetClock);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat32(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const fmi3Float32,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetFloat32")
            }
            const _: fmi3SetFloat32TYPE = Some(fmi3SetFloat32);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const fmi3Float64,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::set_float64::<$m>(
                    instance,
                    valueReferences,
                    nValueReferences,
                    values,
                    nValues,
                )
            }
            const _: fmi3SetFloat64TYPE = Some(fmi3SetFloat64);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt8(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const fmi3Int8,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetInt8")
            }
            const _: fmi3SetInt8TYPE = Some(fmi3SetInt8);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt8(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const fmi3UInt8,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetUInt8")
            }
            const _: fmi3SetUInt8TYPE = Some(fmi3SetUInt8);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt16(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const fmi3Int16,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetInt16")
            }
            const _: fmi3SetInt16TYPE = Some(fmi3SetInt16);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt16(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const fmi3UInt16,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetUInt16")
            }
            const _: fmi3SetUInt16TYPE = Some(fmi3SetUInt16);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const fmi3Int32,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::set_int32::<$m>(
                    instance,
                    valueReferences,
                    nValueReferences,
                    values,
                    nValues,
                )
            }
            const _: fmi3SetInt32TYPE = Some(fmi3SetInt32);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt32(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const fmi3UInt32,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetUInt32")
            }
            const _: fmi3SetUInt32TYPE = Some(fmi3SetUInt32);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt64(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const fmi3Int64,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::set_int64::<$m>(
                    instance,
                    valueReferences,
                    nValueReferences,
                    values,
                    nValues,
                )
            }
            const _: fmi3SetInt64TYPE = Some(fmi3SetInt64);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt64(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const fmi3UInt64,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetUInt64")
            }
            const _: fmi3SetUInt64TYPE = Some(fmi3SetUInt64);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const fmi3Boolean,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::set_boolean::<$m>(
                    instance,
                    valueReferences,
                    nValueReferences,
                    values as *const u8,
                    nValues,
                )
            }
            const _: fmi3SetBooleanTYPE = Some(fmi3SetBoolean);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const fmi3String,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetString")
            }
            const _: fmi3SetStringTYPE = Some(fmi3SetString);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                valueSizes: *const usize,
                values: *const fmi3Binary,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetBinary")
            }
            const _: fmi3SetBinaryTYPE = Some(fmi3SetBinary);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const fmi3Clock,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetClock")
            }
            const _: fmi3SetClockTYPE = Some(fmi3SetClock);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                instance: fmi3Instance,
                valueReference: fmi3ValueReference,
                nDependencies: *mut usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetNumberOfVariableDependencies")
            }
            const _: fmi3GetNumberOfVariableDependenciesTYPE =
                Some(fmi3GetNumberOfVariableDependencies);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                instance: fmi3Instance,
                dependent: fmi3ValueReference,
                elementIndicesOfDependent: *mut usize,
                independents: *mut fmi3ValueReference,
                elementIndicesOfIndependents: *mut usize,
                dependencyKinds: *mut fmi3DependencyKind,
                nDependencies: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetVariableDependencies")
            }
            const _: fmi3GetVariableDependenciesTYPE = Some(fmi3GetVariableDependencies);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(
                instance: fmi3Instance,
                FMUState: *mut fmi3FMUState,
            ) -> fmi3Status {
                $crate::api::get_fmu_state::<$m>(instance, FMUState)
            }
            const _: fmi3GetFMUStateTYPE = Some(fmi3GetFMUState);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(
                instance: fmi3Instance,
                FMUState: fmi3FMUState,
            ) -> fmi3Status {
                $crate::api::set_fmu_state::<$m>(instance, FMUState)
            }
            const _: fmi3SetFMUStateTYPE = Some(fmi3SetFMUState);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                instance: fmi3Instance,
                FMUState: *mut fmi3FMUState,
            ) -> fmi3Status {
                $crate::api::free_fmu_state::<$m>(instance, FMUState)
            }
            const _: fmi3FreeFMUStateTYPE = Some(fmi3FreeFMUState);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                instance: fmi3Instance,
                FMUState: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                $crate::api::serialized_fmu_state_size::<$m>(instance, FMUState, size)
            }
            const _: fmi3SerializedFMUStateSizeTYPE = Some(fmi3SerializedFMUStateSize);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                instance: fmi3Instance,
                FMUState: fmi3FMUState,
                serializedState: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                $crate::api::serialize_fmu_state::<$m>(instance, FMUState, serializedState, size)
            }
            const _: fmi3SerializeFMUStateTYPE = Some(fmi3SerializeFMUState);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                instance: fmi3Instance,
                serializedState: *const fmi3Byte,
                size: usize,
                FMUState: *mut fmi3FMUState,
            ) -> fmi3Status {
                $crate::api::deserialize_fmu_state::<$m>(instance, serializedState, size, FMUState)
            }
            const _: fmi3DeserializeFMUStateTYPE = Some(fmi3DeserializeFMUState);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                instance: fmi3Instance,
                unknowns: *const fmi3ValueReference,
                nUnknowns: usize,
                knowns: *const fmi3ValueReference,
                nKnowns: usize,
                seed: *const fmi3Float64,
                nSeed: usize,
                sensitivity: *mut fmi3Float64,
                nSensitivity: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetDirectionalDerivative")
            }
            const _: fmi3GetDirectionalDerivativeTYPE = Some(fmi3GetDirectionalDerivative);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                instance: fmi3Instance,
                unknowns: *const fmi3ValueReference,
                nUnknowns: usize,
                knowns: *const fmi3ValueReference,
                nKnowns: usize,
                seed: *const fmi3Float64,
                nSeed: usize,
                sensitivity: *mut fmi3Float64,
                nSensitivity: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetAdjointDerivative")
            }
            const _: fmi3GetAdjointDerivativeTYPE = Some(fmi3GetAdjointDerivative);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3EnterConfigurationMode")
            }
            const _: fmi3EnterConfigurationModeTYPE = Some(fmi3EnterConfigurationMode);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3ExitConfigurationMode")
            }
            const _: fmi3ExitConfigurationModeTYPE = Some(fmi3ExitConfigurationMode);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                intervals: *mut fmi3Float64,
                qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetIntervalDecimal")
            }
            const _: fmi3GetIntervalDecimalTYPE = Some(fmi3GetIntervalDecimal);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                counters: *mut fmi3UInt64,
                resolutions: *mut fmi3UInt64,
                qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetIntervalFraction")
            }
            const _: fmi3GetIntervalFractionTYPE = Some(fmi3GetIntervalFraction);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                shifts: *mut fmi3Float64,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetShiftDecimal")
            }
            const _: fmi3GetShiftDecimalTYPE = Some(fmi3GetShiftDecimal);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                counters: *mut fmi3UInt64,
                resolutions: *mut fmi3UInt64,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetShiftFraction")
            }
            const _: fmi3GetShiftFractionTYPE = Some(fmi3GetShiftFraction);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                intervals: *const fmi3Float64,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetIntervalDecimal")
            }
            const _: fmi3SetIntervalDecimalTYPE = Some(fmi3SetIntervalDecimal);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                counters: *const fmi3UInt64,
                resolutions: *const fmi3UInt64,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetIntervalFraction")
            }
            const _: fmi3SetIntervalFractionTYPE = Some(fmi3SetIntervalFraction);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                shifts: *const fmi3Float64,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetShiftDecimal")
            }
            const _: fmi3SetShiftDecimalTYPE = Some(fmi3SetShiftDecimal);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                counters: *const fmi3UInt64,
                resolutions: *const fmi3UInt64,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetShiftFraction")
            }
            const _: fmi3SetShiftFractionTYPE = Some(fmi3SetShiftFraction);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(
                instance: fmi3Instance,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3EvaluateDiscreteStates")
            }
            const _: fmi3EvaluateDiscreteStatesTYPE = Some(fmi3EvaluateDiscreteStates);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                instance: fmi3Instance,
                discreteStatesNeedUpdate: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean,
                nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
                valuesOfContinuousStatesChanged: *mut fmi3Boolean,
                nextEventTimeDefined: *mut fmi3Boolean,
                nextEventTime: *mut fmi3Float64,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3UpdateDiscreteStates")
            }
            const _: fmi3UpdateDiscreteStatesTYPE = Some(fmi3UpdateDiscreteStates);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3EnterContinuousTimeMode")
            }
            const _: fmi3EnterContinuousTimeModeTYPE = Some(fmi3EnterContinuousTimeMode);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                instance: fmi3Instance,
                noSetFMUStatePriorToCurrentPoint: u8,
                enterEventMode: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3CompletedIntegratorStep")
            }
            // Booleans by value are read as bytes (any non-zero is true): the signature is
            // fmi-sys's with `u8` in place of `fmi3Boolean` at exactly those positions.
            const _: fmi3CompletedIntegratorStepTYPE = Some(unsafe {
                ::std::mem::transmute::<
                    unsafe extern "C" fn(
                        fmi3Instance,
                        u8,
                        *mut fmi3Boolean,
                        *mut fmi3Boolean,
                    ) -> fmi3Status,
                    unsafe extern "C" fn(
                        fmi3Instance,
                        fmi3Boolean,
                        *mut fmi3Boolean,
                        *mut fmi3Boolean,
                    ) -> fmi3Status,
                >(fmi3CompletedIntegratorStep)
            });
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(
                instance: fmi3Instance,
                time: fmi3Float64,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetTime")
            }
            const _: fmi3SetTimeTYPE = Some(fmi3SetTime);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                instance: fmi3Instance,
                continuousStates: *const fmi3Float64,
                nContinuousStates: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3SetContinuousStates")
            }
            const _: fmi3SetContinuousStatesTYPE = Some(fmi3SetContinuousStates);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                instance: fmi3Instance,
                derivatives: *mut fmi3Float64,
                nContinuousStates: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetContinuousStateDerivatives")
            }
            const _: fmi3GetContinuousStateDerivativesTYPE =
                Some(fmi3GetContinuousStateDerivatives);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                instance: fmi3Instance,
                eventIndicators: *mut fmi3Float64,
                nEventIndicators: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetEventIndicators")
            }
            const _: fmi3GetEventIndicatorsTYPE = Some(fmi3GetEventIndicators);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                instance: fmi3Instance,
                continuousStates: *mut fmi3Float64,
                nContinuousStates: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetContinuousStates")
            }
            const _: fmi3GetContinuousStatesTYPE = Some(fmi3GetContinuousStates);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                instance: fmi3Instance,
                nominals: *mut fmi3Float64,
                nContinuousStates: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetNominalsOfContinuousStates")
            }
            const _: fmi3GetNominalsOfContinuousStatesTYPE =
                Some(fmi3GetNominalsOfContinuousStates);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                instance: fmi3Instance,
                nEventIndicators: *mut usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetNumberOfEventIndicators")
            }
            const _: fmi3GetNumberOfEventIndicatorsTYPE = Some(fmi3GetNumberOfEventIndicators);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                instance: fmi3Instance,
                nContinuousStates: *mut usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetNumberOfContinuousStates")
            }
            const _: fmi3GetNumberOfContinuousStatesTYPE = Some(fmi3GetNumberOfContinuousStates);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3EnterStepMode")
            }
            const _: fmi3EnterStepModeTYPE = Some(fmi3EnterStepMode);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                orders: *const fmi3Int32,
                values: *mut fmi3Float64,
                nValues: usize,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3GetOutputDerivatives")
            }
            const _: fmi3GetOutputDerivativesTYPE = Some(fmi3GetOutputDerivatives);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                instance: fmi3Instance,
                currentCommunicationPoint: fmi3Float64,
                communicationStepSize: fmi3Float64,
                noSetFMUStatePriorToCurrentPoint: u8,
                eventHandlingNeeded: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean,
                earlyReturn: *mut fmi3Boolean,
                lastSuccessfulTime: *mut fmi3Float64,
            ) -> fmi3Status {
                $crate::api::do_step::<$m>(
                    instance,
                    currentCommunicationPoint,
                    communicationStepSize,
                    eventHandlingNeeded,
                    terminateSimulation,
                    earlyReturn,
                    lastSuccessfulTime,
                )
            }
            // Booleans by value are read as bytes (any non-zero is true): the signature is
            // fmi-sys's with `u8` in place of `fmi3Boolean` at exactly those positions.
            const _: fmi3DoStepTYPE = Some(unsafe {
                ::std::mem::transmute::<
                    unsafe extern "C" fn(
                        fmi3Instance,
                        fmi3Float64,
                        fmi3Float64,
                        u8,
                        *mut fmi3Boolean,
                        *mut fmi3Boolean,
                        *mut fmi3Boolean,
                        *mut fmi3Float64,
                    ) -> fmi3Status,
                    unsafe extern "C" fn(
                        fmi3Instance,
                        fmi3Float64,
                        fmi3Float64,
                        fmi3Boolean,
                        *mut fmi3Boolean,
                        *mut fmi3Boolean,
                        *mut fmi3Boolean,
                        *mut fmi3Float64,
                    ) -> fmi3Status,
                >(fmi3DoStep)
            });
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                instance: fmi3Instance,
                clockReference: fmi3ValueReference,
                activationTime: fmi3Float64,
            ) -> fmi3Status {
                $crate::api::unsupported::<$m>(instance, "fmi3ActivateModelPartition")
            }
            const _: fmi3ActivateModelPartitionTYPE = Some(fmi3ActivateModelPartition);
        }
    };
}
